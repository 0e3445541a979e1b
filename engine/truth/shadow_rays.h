// Exact shadow rays for the ground truth: a light reaches a surface point when the segment from
// the point toward it (to the light's position; to infinity for a directional light) meets no
// exact surface (truth/exact_surfaces.h). Holes let light through as they let camera rays through:
// ExactScene::intersect goes on past culled back faces and masked texels.
//
// Self-intersection: the segment starts at P + e * n, n the surface's geometric normal turned to
// the light's side, e = kShadowRayOffset * max(1, |P|_inf): relative to the coordinates' size, far
// above double rounding (~1e-16 relative) and the exact intersectors' own t_min (1e-9), far below
// any feature a shadow test in a scene of unit size resolves.
#pragma once

#include "model/lighting.h"
#include "model/punctual.h"
#include "truth/exact_surfaces.h"

#include <glint/scene.h>

#include <vector>

namespace glint {

inline constexpr double kShadowRayOffset = 1e-7;

// The offset origin of a shadow ray from P (geometric normal Ng, either side) toward unit L.
dvec3 shadow_ray_origin(dvec3 P, dvec3 Ng, dvec3 L);

// Whether `light` reaches P (on a surface with geometric normal Ng) unoccluded.
bool light_reaches(const ExactScene& exact, const PunctualLight& light, dvec3 P, dvec3 Ng);

// The exact visibility at one surface hit (its geometric normal), for ShadeContext::visibility:
// light_reaches() for the lights that cast (casts_shadows of their source), 1 for the others.
class ShadowRays final : public LightVisibility {
public:
    ShadowRays(const ExactScene& exact, const Scene& scene, const std::vector<PunctualLight>& lights, dvec3 geometric)
        : exact_(exact), scene_(scene), lights_(lights), geometric_(geometric) {}
    double operator()(size_t index, dvec3 P, dvec3 N, dvec3 L) const override;

private:
    const ExactScene& exact_;
    const Scene& scene_;
    const std::vector<PunctualLight>& lights_;
    dvec3 geometric_;
};

} // namespace glint
