#include "scene/triangulate.h"

#include "scene/normals.h"

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

struct P2 {
    double x, y;
};

double cross(P2 o, P2 a, P2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// The face in its own plane, counter-clockwise: u, v span the plane with u x v = the Newell
// normal, which points along the winding's right-hand side. Empty for a degenerate face.
std::vector<P2> project(const FaceView& face) {
    const std::vector<dvec3>& pos = *face.positions;
    const dvec3 n = newell_normal(pos, face.corners, face.count);
    if (n == dvec3(0)) return {};
    const dvec3 helper = std::fabs(n.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0);
    const dvec3 u = glm::normalize(glm::cross(helper, n));
    const dvec3 v = glm::cross(n, u);
    const dvec3 origin = pos[face.corners[0]];
    std::vector<P2> p(face.count);
    for (size_t i = 0; i < face.count; ++i) {
        const dvec3 d = pos[face.corners[i]] - origin;
        p[i] = {glm::dot(d, u), glm::dot(d, v)};
    }
    return p;
}

// Relative tolerance for "turns the wrong way": collinear corners (a quad with a midpoint on an
// edge) count as convex, as the fan draws them correctly.
double tolerance(const std::vector<P2>& p) {
    double extent = 0;
    for (const P2& q : p) extent = std::max({extent, std::fabs(q.x), std::fabs(q.y)});
    return 1e-12 * extent * extent;
}

bool convex(const std::vector<P2>& p) {
    const size_t n = p.size();
    if (n < 4) return true;
    const double eps = tolerance(p);
    // Left turns everywhere, and winding once: walking a convex ring, the edge direction's x and
    // y components each change sign at most twice. A pentagram turns left at every corner but
    // winds twice (four changes). No trigonometry, so the common case (quads) stays cheap.
    int x_changes = 0, y_changes = 0;
    double last_dx = 0, last_dy = 0;
    // Two laps: the first finds the last non-zero components, the second counts the changes
    // around the whole ring (axis-parallel edges carry no sign).
    for (size_t i = 0; i < 2 * n; ++i) {
        const P2 a = p[i % n], b = p[(i + 1) % n];
        if (i < n && cross(a, b, p[(i + 2) % n]) < -eps) return false;
        const double dx = b.x - a.x, dy = b.y - a.y;
        if (dx != 0) {
            if (i >= n && last_dx != 0 && (dx > 0) != (last_dx > 0)) ++x_changes;
            last_dx = dx;
        }
        if (dy != 0) {
            if (i >= n && last_dy != 0 && (dy > 0) != (last_dy > 0)) ++y_changes;
            last_dy = dy;
        }
    }
    return x_changes <= 2 && y_changes <= 2;
}

// Whether q lies inside or on triangle (a, b, c), counter-clockwise.
bool inside(P2 q, P2 a, P2 b, P2 c, double eps) {
    return cross(a, b, q) >= -eps && cross(b, c, q) >= -eps && cross(c, a, q) >= -eps;
}

} // namespace

bool is_convex_face(const FaceView& face) {
    if (face.count < 4) return true;
    const std::vector<P2> p = project(face);
    return p.empty() || convex(p); // a degenerate face covers no area: any triangulation will do
}

void triangulate_face(const FaceView& face, std::vector<uint32_t>& out) {
    const size_t n = face.count;
    if (n < 3) return;
    const std::vector<P2> p = n < 4 ? std::vector<P2>{} : project(face);
    if (n < 4 || p.empty() || convex(p)) {
        for (size_t i = 1; i + 1 < n; ++i) out.insert(out.end(), {0u, uint32_t(i), uint32_t(i + 1)});
        return;
    }
    const double eps = tolerance(p);
    // The remaining ring as a doubly linked list over corner numbers.
    std::vector<uint32_t> prev(n), next(n);
    for (size_t i = 0; i < n; ++i) {
        prev[i] = uint32_t((i + n - 1) % n);
        next[i] = uint32_t((i + 1) % n);
    }
    auto reflex = [&](uint32_t i) { return cross(p[prev[i]], p[i], p[next[i]]) <= eps; };
    auto is_ear = [&](uint32_t i) {
        const uint32_t a = prev[i], c = next[i];
        if (reflex(i)) return false;
        // No other remaining corner may lie in the triangle; only reflex ones can, so others
        // are skipped cheaply. A corner at the same place as a, i or c (a ring touching itself)
        // does not block the ear.
        for (uint32_t j = next[c]; j != a; j = next[j]) {
            if (!reflex(j)) continue;
            const P2 q = p[j];
            auto same = [&](uint32_t k) { return q.x == p[k].x && q.y == p[k].y; };
            if (same(a) || same(i) || same(c)) continue;
            if (inside(q, p[a], p[i], p[c], eps)) return false;
        }
        return true;
    };
    size_t left = n;
    uint32_t i = 0;
    size_t misses = 0; // corners tried since the last ear
    while (left > 3) {
        if (is_ear(i) || misses >= left) {
            // misses >= left: no ear in a whole lap (a degenerate or self-intersecting ring);
            // clip anyway so the loop ends, covering what can be covered.
            out.insert(out.end(), {prev[i], i, next[i]});
            next[prev[i]] = next[i];
            prev[next[i]] = prev[i];
            --left;
            misses = 0;
            i = prev[i]; // the neighbours' ear status changed; look there first
        } else {
            i = next[i];
            ++misses;
        }
    }
    out.insert(out.end(), {prev[i], i, next[i]});
}

} // namespace glint
