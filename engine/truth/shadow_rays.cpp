#include "truth/shadow_rays.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {

dvec3 shadow_ray_origin(dvec3 P, dvec3 Ng, dvec3 L) {
    const double e = kShadowRayOffset * std::max({1.0, std::abs(P.x), std::abs(P.y), std::abs(P.z)});
    return P + (glm::dot(Ng, L) >= 0.0 ? e : -e) * Ng;
}

bool light_reaches(const ExactScene& exact, const PunctualLight& light, dvec3 P, dvec3 Ng) {
    if (light.kind == PunctualKind::directional) {
        const dvec3 L = -light.direction;
        return !exact.intersect(Ray{shadow_ray_origin(P, Ng, L), L}).hit();
    }
    const dvec3 origin = shadow_ray_origin(P, Ng, light.position - P);
    const dvec3 d = light.position - origin;
    const double distance = glm::length(d);
    if (!(distance > 0.0)) return true; // the light sits on the point
    const SurfaceHit h = exact.intersect(Ray{origin, d / distance});
    return !(h.hit() && h.t < distance);
}

double ShadowRays::operator()(size_t index, dvec3 P, dvec3, dvec3) const {
    const PunctualLight& light = lights_.at(index);
    if (!casts_shadows(scene_, scene_.lights.at(light.source))) return 1.0;
    return light_reaches(exact_, light, P, geometric_) ? 1.0 : 0.0;
}

} // namespace glint
