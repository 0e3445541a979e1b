// Exact surfaces for the ground truth: analytic intersection and normals for the shapes that have
// them (sphere, icosphere as its sphere, plane, disk, cylinder, torus, cube as its box), and the
// triangles themselves, with interpolated normals, for the rest (teapot at a fine tessellation,
// zigzag, meshes from files).
#pragma once

#include "scene/camera.h"
#include "scene/world.h"
#include "truth/raycast.h"

#include <glint/scene.h>

#include <memory>
#include <vector>

namespace glint {

struct SurfaceHit {
    double t = std::numeric_limits<double>::infinity();
    dvec3 position{0};
    dvec3 normal{0, 1, 0};    // unit, world space, the surface's outward (front) side
    dvec3 geometric{0, 1, 0}; // unit front-side geometric normal (decides which side the ray hit)
    dvec3 tint{1};
    dvec2 uv0{0.0}, uv1{0.0}; // texture coordinates (meshes; analytic shapes have none: 0)
    uint32_t material = 0;
    uint32_t object = UINT32_MAX;
    bool hit() const { return object != UINT32_MAX; }
};

// Meshes whose material culls back faces or masks by alpha (model/texturing.h) have holes there:
// intersect() goes on past them, as the renderers do.
class ExactScene {
public:
    // teapot_tessellation: the per-patch tessellation that stands for the Bezier surface.
    explicit ExactScene(const Scene& scene, int teapot_tessellation = 64);
    ~ExactScene();
    SurfaceHit intersect(const Ray& ray) const;

    struct Analytic;
    struct MeshPart;

private:
    std::vector<std::unique_ptr<Analytic>> analytic_;
    std::vector<std::unique_ptr<MeshPart>> meshes_;
    const Scene* scene_ = nullptr;
};

} // namespace glint
