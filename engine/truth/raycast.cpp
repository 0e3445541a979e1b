#include "truth/raycast.h"

#include <algorithm>
#include <cmath>

namespace glint {

TriangleBvh::TriangleBvh(const WorldMesh& world) : world_(world) {
    size_t n = world.triangle_count();
    order_.resize(n);
    centroids_.resize(n);
    for (size_t t = 0; t < n; ++t) {
        order_[t] = uint32_t(t);
        centroids_[t] = (world.positions[world.triangles[3 * t]] + world.positions[world.triangles[3 * t + 1]] +
                         world.positions[world.triangles[3 * t + 2]]) /
                        3.0;
    }
    nodes_.reserve(2 * n / 2 + 1);
    if (n > 0) build(0, uint32_t(n), 0);
}

uint32_t TriangleBvh::build(uint32_t first, uint32_t count, int depth) {
    Node node;
    node.lo = dvec3(std::numeric_limits<double>::infinity());
    node.hi = -node.lo;
    for (uint32_t i = first; i < first + count; ++i)
        for (int k = 0; k < 3; ++k) {
            const dvec3& p = world_.positions[world_.triangles[3 * order_[i] + k]];
            node.lo = glm::min(node.lo, p);
            node.hi = glm::max(node.hi, p);
        }
    uint32_t index = uint32_t(nodes_.size());
    nodes_.push_back(node);
    if (count <= 4 || depth > 48) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    }
    dvec3 extent = node.hi - node.lo;
    int axis = extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
    uint32_t mid = first + count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                     [&](uint32_t a, uint32_t b) { return centroids_[a][axis] < centroids_[b][axis]; });
    uint32_t left = build(first, mid - first, depth + 1);
    uint32_t right = build(mid, first + count - mid, depth + 1);
    nodes_[index].left = left;
    nodes_[index].right = right;
    return index;
}

namespace {

bool hit_box(const dvec3& lo, const dvec3& hi, const Ray& r, const dvec3& inv, double t_min, double t_max) {
    for (int k = 0; k < 3; ++k) {
        double t0 = (lo[k] - r.origin[k]) * inv[k];
        double t1 = (hi[k] - r.origin[k]) * inv[k];
        if (t0 > t1) std::swap(t0, t1);
        t_min = std::max(t_min, t0);
        t_max = std::min(t_max, t1);
        if (t_max < t_min) return false;
    }
    return true;
}

} // namespace

Hit TriangleBvh::intersect(const Ray& ray, double t_min, double t_max) const {
    Hit best;
    if (nodes_.empty()) return best;
    dvec3 inv(1.0 / ray.direction.x, 1.0 / ray.direction.y, 1.0 / ray.direction.z);
    uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        if (!hit_box(n.lo, n.hi, ray, inv, t_min, std::min(t_max, best.t))) continue;
        if (n.count == 0) {
            stack[top++] = n.left;
            stack[top++] = n.right;
            continue;
        }
        for (uint32_t i = n.first; i < n.first + n.count; ++i) {
            uint32_t t = order_[i];
            const dvec3& p0 = world_.positions[world_.triangles[3 * t]];
            const dvec3& p1 = world_.positions[world_.triangles[3 * t + 1]];
            const dvec3& p2 = world_.positions[world_.triangles[3 * t + 2]];
            // Moller-Trumbore.
            dvec3 e1 = p1 - p0, e2 = p2 - p0;
            dvec3 pv = glm::cross(ray.direction, e2);
            double det = glm::dot(e1, pv);
            if (std::abs(det) < 1e-300) continue;
            double inv_det = 1.0 / det;
            dvec3 tv = ray.origin - p0;
            double u = glm::dot(tv, pv) * inv_det;
            if (u < 0.0 || u > 1.0) continue;
            dvec3 qv = glm::cross(tv, e1);
            double v = glm::dot(ray.direction, qv) * inv_det;
            if (v < 0.0 || u + v > 1.0) continue;
            double tt = glm::dot(e2, qv) * inv_det;
            if (tt <= t_min || tt >= std::min(t_max, best.t)) continue;
            best.t = tt;
            best.triangle = t;
            best.b1 = u;
            best.b2 = v;
        }
    }
    return best;
}

} // namespace glint
