// The Utah teapot's control points (Martin Newell's 1975 data, public domain), Z-up as published.
#pragma once

namespace glint {

// One bicubic Bezier patch: control point (i, j) is p[4*i + j]; i runs along the patch's u
// parameter, j along v. With S(u, v) = sum B_i(u) B_j(v) p[4i+j], cross(dS/dv, dS/du) points out
// of the teapot for every patch of the table (checked: every patch adds positive volume).
struct TeapotPatch {
    double p[16][3];
};

inline constexpr int teapot_patch_count = 32;
extern const TeapotPatch teapot_patches[teapot_patch_count];

} // namespace glint
