// Tessellation of the analytic shapes into polygon meshes, with the shapes' own normals.
//
// Contract for every primitive: faces are wound counter-clockwise seen from outside (front faces
// for the renderer), normals are unit length and analytic where the surface has them (sphere,
// cylinder side, torus, teapot via patch derivatives), and vertices on a seam are duplicated so
// every vertex has one normal. Quads stay quads.
#pragma once

#include <glint/scene.h>

namespace glint {

// Sphere (UV): vertex (i, j), i in [0, rings], j in [0, segments], at theta = pi*i/rings from the
// +Y pole and phi = 2*pi*j/segments from +X toward +Z; normal (sin t cos p, cos t, sin t sin p).
// Pole rows are triangles, other rows quads.
Mesh make_sphere(const SphereShape& s);
Mesh make_icosphere(const IcosphereShape& s);
// Plane in XZ centred at the origin, normal +Y, `subdivisions` quads per side.
Mesh make_plane(const PlaneShape& s);
// Axis-aligned cube centred at the origin with edge `size`: 8 shared corner positions per
// subdivision grid, quads, no normals (so `average` gives the lecture's averaged-normal cube and
// `automatic`/`face` give the faceted one; tessellate() picks face normals for `automatic`).
Mesh make_cube(const CubeShape& s);
Mesh make_cylinder(const CylinderShape& s);
Mesh make_torus(const TorusShape& s);
Mesh make_teapot(const TeapotShape& s);
Mesh make_zigzag(const ZigzagShape& s);
Mesh make_disk(const DiskShape& s);

// The shape's mesh, with the normals the shape naturally has (may be empty for cube/zigzag/mesh
// files without normals; normals.h fills them).
Mesh tessellate(const Shape& shape);

} // namespace glint
