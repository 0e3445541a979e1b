// Face and vertex normals for polygon meshes.
#pragma once

#include <glint/scene.h>

#include <vector>

namespace glint {

// Unit normal of the polygon positions[indices[0..count)] by Newell's method, oriented by its
// counter-clockwise winding; zero vector when it is degenerate (zero area relative to its size,
// fewer than 3 vertices, or not finite). face_normal and the world builder share it.
dvec3 newell_normal(const std::vector<dvec3>& positions, const uint32_t* indices, size_t count);

// Unit normal of face f by Newell's method (robust for non-planar polygons), oriented by the
// counter-clockwise winding. Zero vector for a degenerate (zero-area) face.
dvec3 face_normal(const Mesh& mesh, size_t f);
// Average of the face's vertex positions (the lecture's centroid for flat shading).
dvec3 face_centroid(const Mesh& mesh, size_t f);

// Returns the mesh with exactly one unit normal per vertex, splitting vertices where needed:
// - automatic: keeps the mesh's normals if it has them (zero-length ones are replaced by the
//   averaged normal), else as `average`;
// - average: a vertex's normal is the normalized sum of the unit normals of the faces that use
//   its position (positions are matched exactly, so seam duplicates are welded); with
//   crease_deg > 0 a face only joins the sum of faces within crease_deg of it, which splits
//   vertices at hard edges;
// - face: every face gets its own vertices carrying its face normal (corners of faces whose
//   normals are bit-identical, e.g. a subdivided plane, may share a vertex: nothing differs).
// `average` without creases keeps the vertex array as is; creases and `face` split vertices
// (and renumber them in order of first use; colours follow their vertex).
// Degenerate faces contribute nothing; a vertex with no usable normal gets its face's normal or,
// failing that, +Y, so the result never holds a zero or NaN normal.
Mesh with_normals(const Mesh& mesh, NormalMode mode, double crease_deg);

} // namespace glint
