// Ray casting against the world's triangles (double precision, BVH). Used by the CPU renderers;
// the hit's barycentrics are the perspective-correct ones a rasteriser interpolates with.
#pragma once

#include "scene/camera.h"
#include "scene/world.h"

#include <limits>
#include <vector>

namespace glint {

struct Hit {
    double t = std::numeric_limits<double>::infinity();
    uint32_t triangle = UINT32_MAX;
    double b1 = 0, b2 = 0; // weights of the triangle's 2nd and 3rd vertex; the 1st gets 1-b1-b2
    bool hit() const { return triangle != UINT32_MAX; }
};

class TriangleBvh {
public:
    explicit TriangleBvh(const WorldMesh& world);
    // Nearest hit with t in (t_min, t_max).
    Hit intersect(const Ray& ray, double t_min = 0.0, double t_max = std::numeric_limits<double>::infinity()) const;

private:
    struct Node {
        dvec3 lo, hi;
        uint32_t first = 0, count = 0; // leaf: triangles [first, first+count) of order_
        uint32_t left = 0, right = 0;  // inner: children
    };
    uint32_t build(uint32_t first, uint32_t count, int depth);
    const WorldMesh& world_;
    std::vector<uint32_t> order_;
    std::vector<dvec3> centroids_;
    std::vector<Node> nodes_;
};

} // namespace glint
