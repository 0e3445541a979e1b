// The Utah teapot: Martin Newell's 32 bicubic Bezier patches (teapot_data.cpp), evaluated on a
// grid per patch with normals from the patch derivatives.
#include "scene/primitives.h"
#include "scene/teapot_data.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

// Height of the published data: the bottom sits at z = 0 and the knob's top at z = 3.15 (both are
// patch corners, and no control point lies outside that range, so the surface spans exactly it).
constexpr double teapot_height = 3.15;

// Cubic Bernstein weights at t = k/n, with s = (n-k)/n formed from integers so that the reversed
// parameter (n-k) swaps t and s exactly.
struct Weights {
    double t, s;
    Weights(int k, int n) : t(double(k) / n), s(double(n - k) / n) {}
};

// sum B_i(t) p_i, summed in an order that is symmetric under reversing the control points
// (p3..p0 at s gives the same bits as p0..p3 at t), so that two patches sharing an edge give
// bit-identical points along it whichever way their parameters run; normals.cpp then welds the
// seam. Four equal points (a collapsed patch edge) give exactly that point. At t = 0 and t = 1 the
// weights are exactly 1 and 0, so edges and corners reproduce their control points.
dvec3 cubic_point(const dvec3 p[4], const Weights& w) {
    if (p[0] == p[1] && p[1] == p[2] && p[2] == p[3]) return p[0];
    const double st = w.s * w.t;
    const double b0 = w.s * w.s * w.s, b1 = 3 * st * w.s, b2 = 3 * st * w.t, b3 = w.t * w.t * w.t;
    return (b0 * p[0] + b3 * p[3]) + (b1 * p[1] + b2 * p[2]);
}

// d/dt sum B_i(t) p_i = 3 sum b_i(t) (p_{i+1} - p_i), b the quadratic Bernstein weights; exactly
// zero for four equal points.
dvec3 cubic_derivative(const dvec3 p[4], const Weights& w) {
    return 3.0 * (w.s * w.s * (p[1] - p[0]) + 2 * w.s * w.t * (p[2] - p[1]) + w.t * w.t * (p[3] - p[2]));
}

struct SurfacePoint {
    dvec3 position, du, dv, duv;
};

// S(u, v) = sum B_i(u) B_j(v) p[4i + j] (teapot_data.h), with its first derivatives and the mixed
// one: first along v for each row i, then along u.
SurfacePoint evaluate(const dvec3 p[16], const Weights& u, const Weights& v) {
    dvec3 rows[4], rows_dv[4];
    for (int i = 0; i < 4; ++i) {
        rows[i] = cubic_point(p + 4 * i, v);
        rows_dv[i] = cubic_derivative(p + 4 * i, v);
    }
    return {cubic_point(rows, u), cubic_derivative(rows, u), cubic_point(rows_dv, u), cubic_derivative(rows_dv, u)};
}

// Outward normal cross(dS/dv, dS/du) (teapot_data.h). Where an edge of the patch collapses to a
// point (the knob's top, the bottom's centre) one derivative vanishes; there the first-order
// term gives the limit: with dS/dv ~ (u - u0) d2S/dudv near a collapsed edge u = u0, the normal
// is sign(u - u0) cross(d2S/dudv, dS/du), and likewise for a collapsed v edge. If that fails too
// (a derivative that does not turn), step a little toward the patch centre; +Y is the last resort.
dvec3 patch_normal(const dvec3 p[16], int a, int b, int grid, double scale) {
    const double tiny = 1e-12 * scale * scale;
    const double u = double(a) / grid, v = double(b) / grid;
    const SurfacePoint s = evaluate(p, Weights(a, grid), Weights(b, grid));
    dvec3 n = glm::cross(s.dv, s.du);
    if (glm::length(n) > tiny) return glm::normalize(n);
    if (glm::length(s.dv) <= glm::length(s.du))
        n = (u < 0.5 ? 1.0 : -1.0) * glm::cross(s.duv, s.du);
    else
        n = (v < 0.5 ? 1.0 : -1.0) * glm::cross(s.dv, s.duv);
    if (glm::length(n) > tiny) return glm::normalize(n);
    // A parameter step of 1e-4 toward the centre: (a, b) on a grid 10^4 times finer.
    const int fine = 10000 * grid;
    const SurfacePoint t = evaluate(p, Weights(10000 * a + (2 * a < grid ? 1 : -1), fine),
                                    Weights(10000 * b + (2 * b < grid ? 1 : -1), fine));
    n = glm::cross(t.dv, t.du);
    if (glm::length(n) > tiny * 1e-8) return glm::normalize(n);
    return {0, 1, 0};
}

} // namespace

// Orientation and scale: the data is Z-up with the spout toward +X; (x, y, z) -> (x, z, -y) is a
// rotation (det +1) that makes it +Y up, keeps the spout at +X and keeps every face's winding.
// It is scaled by size/3.15 so its height is `size`, and moved so its height is centred on y = 0
// (y in [-size/2, size/2]); the body's axis stays on the Y axis (the spout reaches further than
// the handle, so the x extent is not centred).
Mesh make_teapot(const TeapotShape& s) {
    const int n = std::clamp(s.tessellation, 1, 1024); // 32 (n+1)^2 vertices
    const double scale = s.size / teapot_height;
    Mesh mesh;
    for (const TeapotPatch& patch : teapot_patches) {
        // Transform the control points, not the evaluated points: shared control points stay
        // bit-identical, so shared edges and collapsed edges do too (see cubic_point).
        dvec3 p[16];
        for (int k = 0; k < 16; ++k) {
            const double* c = patch.p[k];
            p[k] = dvec3(c[0], c[2], -c[1]) * scale - dvec3(0, s.size / 2, 0);
        }
        // Grid vertex (a, b) at u = a/n, v = b/n; index base + a*(n+1) + b.
        const uint32_t base = uint32_t(mesh.positions.size());
        for (int a = 0; a <= n; ++a) {
            for (int b = 0; b <= n; ++b) {
                mesh.positions.push_back(evaluate(p, Weights(a, n), Weights(b, n)).position);
                mesh.normals.push_back(patch_normal(p, a, b, n, scale));
            }
        }
        // (a,b) -> (a,b+1) -> (a+1,b+1) steps along v then u, so cross(e1, e2) follows
        // cross(dS/dv, dS/du), the outward normal. At a collapsed edge the quad loses a repeated
        // corner and becomes a triangle (like the sphere's pole rows).
        const auto at = [&](int a, int b) { return base + uint32_t(a * (n + 1) + b); };
        for (int a = 0; a < n; ++a) {
            for (int b = 0; b < n; ++b) {
                const uint32_t quad[4] = {at(a, b), at(a, b + 1), at(a + 1, b + 1), at(a + 1, b)};
                uint32_t face[4];
                size_t count = 0;
                for (int k = 0; k < 4; ++k) {
                    const uint32_t next = quad[(k + 1) % 4];
                    if (mesh.positions[quad[k]] != mesh.positions[next]) face[count++] = quad[k];
                }
                if (count >= 3) mesh.add_face(face, count);
            }
        }
    }
    return mesh;
}

} // namespace glint
