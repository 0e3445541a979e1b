#include "scene/framing.h"

#include "scene/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {

dvec3 default_toward_eye() { return glm::normalize(dvec3(1, 0.8, 2)); }

namespace {

// toward_eye: unit. Written so that the default framing gives the bytes it gave before it was
// shared (model_scene.cpp had it): no second normalization.
Camera frame_along(const Camera& from, const dvec3& toward_eye, const dvec3& lo, const dvec3& hi) {
    const bool empty = lo.x > hi.x || lo.y > hi.y || lo.z > hi.z;
    dvec3 center = empty ? dvec3(0.0) : 0.5 * (lo + hi);
    double radius = empty ? 0.0 : 0.5 * glm::length(hi - lo);
    if (!(radius > 1e-9)) radius = 1; // a point or nothing: a unit sphere around it
    Camera c = from;
    double distance;
    if (c.projection == Projection::orthographic) {
        c.ymag = 1.1 * radius;
        c.xmag = 0;
        distance = 2 * radius; // any distance outside the sphere sees the same image
    } else {
        distance = 1.1 * radius / std::sin(0.5 * glm::radians(c.fov_y_deg));
    }
    c.target = center;
    c.eye = center + toward_eye * distance;
    c.near_plane = c.projection == Projection::orthographic ? 0.0 : std::max(distance - 2 * radius, distance * 1e-3);
    c.far_plane = distance + 2 * radius;
    return c;
}

} // namespace

Camera frame_bounds(const Camera& from, const dvec3& lo, const dvec3& hi) {
    return frame_along(from, glm::normalize(from.eye - from.target), lo, hi);
}

Camera default_framing(const dvec3& lo, const dvec3& hi) {
    Camera from;
    from.up = dvec3(0, 1, 0);
    from.fov_y_deg = default_framing_fov_y_deg;
    return frame_along(from, default_toward_eye(), lo, hi);
}

void scene_bounds(const Scene& scene, dvec3& lo, dvec3& hi) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    lo = dvec3(inf);
    hi = dvec3(-inf);
    for (const dvec3& p : build_world(scene).positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
}

} // namespace glint
