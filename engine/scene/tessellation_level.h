// One number for how finely a procedural shape is tessellated: the level L that a scene object
// may carry ("tessellation": L) and that `--quality auto` and `glint sweep` vary, and the face
// count a shape tessellates to (for the loaders' limits and the work model).
#pragma once

#include <glint/scene.h>

#include <cstdint>

namespace glint {

// The tessellation that level L gives each procedural shape (model files are left as they are):
//   sphere segments 2L, rings L; torus segments 2L, rings L; cylinder and disk segments 2L;
//   icosphere subdivisions round(log2(L/2)) clamped to [0, 7]; plane subdivisions max(1, L/2);
//   cube subdivisions max(1, L/8); teapot max(1, L/4) per patch edge; zigzag unchanged (its
//   folds are the geometry, not an approximation). L <= 0 returns the shape unchanged.
Shape retessellate(const Shape& shape, int level);

// Whether level L changes this shape at all (false for meshes and zigzags).
bool has_tessellation_level(const Shape& shape);

// Polygon faces the shape tessellates to (scene/primitives.h), without tessellating: an upper
// bound for cylinder caps, exact otherwise.
uint64_t shape_face_count(const Shape& shape);

} // namespace glint
