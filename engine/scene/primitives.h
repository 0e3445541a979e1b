// Tessellation of the analytic shapes into polygon meshes, with the shapes' own normals.
//
// Contract for every primitive: faces are wound counter-clockwise seen from outside (front faces
// for the renderer), normals are unit length and analytic where the surface has them (sphere,
// cylinder side, torus, teapot via patch derivatives), and vertices on a seam are duplicated so
// every vertex has one normal. Quads stay quads. Counts below the minimum a shape needs are raised
// to it: segments >= 3, rings >= 2 (sphere) or 3 (torus), plane/cube subdivisions, folds and
// tessellation >= 1; icosphere subdivisions are clamped to [0, 8] and tessellation to <= 1024.
#pragma once

#include <glint/scene.h>

namespace glint {

// Sphere (UV): vertex (i, j), i in [0, rings], j in [0, segments], at theta = pi*i/rings from the
// +Y pole and phi = 2*pi*j/segments from +X toward +Z; normal (sin t cos p, cos t, sin t sin p).
// Pole rows are triangles, other rows quads; pole triangle j uses pole vertex (0, j) or
// (rings, j), so the last pole copies (j = segments) are unused.
Mesh make_sphere(const SphereShape& s);
// Icosahedron split 1-to-4 `subdivisions` times, midpoints projected to the sphere; vertices are
// shared (no seams), normal = position / radius.
Mesh make_icosphere(const IcosphereShape& s);
// Plane in XZ centred at the origin, normal +Y, `subdivisions` quads per side.
Mesh make_plane(const PlaneShape& s);
// Axis-aligned cube centred at the origin with edge `size`: 8 shared corner positions per
// subdivision grid, quads, no normals (so `average` gives the lecture's averaged-normal cube and
// `automatic`/`face` give the faceted one; tessellate() picks face normals for `automatic`).
Mesh make_cube(const CubeShape& s);
// Cylinder along Y centred at the origin (y in [-height/2, height/2]): side column j in
// [0, segments] (phi from +X toward +Z, seam duplicated) holds vertices 2j (bottom) and 2j+1
// (top), with radial normals; with `caps`, each cap is one polygon with its own ring of vertices
// and normal +-Y (so flat shading lights it once).
Mesh make_cylinder(const CylinderShape& s);
// Torus in XZ around Y: vertex (i, j), index i*(rings+1) + j, at phi = 2 pi i/segments around Y
// and theta = 2 pi j/rings around the tube (0 at the outer equator, then toward +Y); position
// ((R + r cos t) cos p, r sin t, (R + r cos t) sin p), normal (cos t cos p, sin t, cos t sin p).
Mesh make_torus(const TorusShape& s);
// Utah teapot (teapot.cpp): +Y up, spout toward +X, height `size` centred on y = 0, body axis on
// the Y axis; (tessellation+1)^2 vertices and tessellation^2 faces per patch (triangles where a
// patch edge collapses to a point, at the knob's top and the bottom's centre).
Mesh make_teapot(const TeapotShape& s);
// Corrugated strip in XY along +X, x in [-width/2, width/2], y in [-depth/2, depth/2]: `folds`
// fold lines alternating ridge (z = +amplitude, first) and valley (z = -amplitude), and end
// lines at z = 0 reached by half segments, so every face has the same slope. Column c holds
// vertices 2c (y = -depth/2) and 2c+1. No normals. With `average` every fold vertex gets exactly
// +Z (to rounding); the end columns lie on one face each and so keep that face's tilted normal:
// a strip's boundary vertex has no mirror face, whatever the end segments look like.
Mesh make_zigzag(const ZigzagShape& s);
// Disk in XZ, normal +Y: a fan of `segments` triangles around a centre vertex (index 0), ring
// vertex j at index 1 + j, so Gouraud and Phong have an interior vertex to interpolate from.
Mesh make_disk(const DiskShape& s);

// The shape's mesh, with the normals the shape naturally has (may be empty for cube/zigzag/mesh
// files without normals; normals.h fills them).
Mesh tessellate(const Shape& shape);

} // namespace glint
