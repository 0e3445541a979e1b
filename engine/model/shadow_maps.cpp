#include "model/shadow_maps.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace glint {

namespace {

std::array<dvec3, 8> corners(dvec3 lo, dvec3 hi) {
    std::array<dvec3, 8> c;
    for (int i = 0; i < 8; ++i) c[i] = dvec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    return c;
}

// An up vector that is not parallel to `axis`.
dvec3 up_for(dvec3 axis) { return std::abs(axis.y) < 0.99 ? dvec3(0, 1, 0) : dvec3(1, 0, 0); }

// A perspective layer at `origin` looking along unit `axis`, fov_deg wide on both axes, its depth
// range fitted to the box.
ShadowLayer perspective_layer(dvec3 origin, dvec3 axis, dvec3 up, double fov_deg, int resolution, dvec3 lo, dvec3 hi) {
    ShadowLayer l;
    l.view = glm::lookAtRH(origin, origin + axis, up);
    double nearest = std::numeric_limits<double>::infinity(), farthest = 0;
    for (dvec3 c : corners(lo, hi)) {
        double depth = glm::dot(c - origin, axis);
        nearest = std::min(nearest, depth);
        farthest = std::max(farthest, depth);
    }
    // Depth along the axis of any point of the box lies between its corners' (it is linear).
    l.far_plane = std::max(farthest * 1.01, 1e-3);
    l.near_plane = std::max(nearest * 0.99, l.far_plane * 1e-3);
    if (l.near_plane >= l.far_plane) l.near_plane = l.far_plane * 1e-3;
    double half = std::tan(fov_deg * std::numbers::pi / 360.0);
    l.view_proj = glm::perspectiveRH_ZO(glm::radians(fov_deg), 1.0, l.near_plane, l.far_plane) * l.view;
    l.texel_scale = 2.0 * half / resolution;
    l.origin = origin;
    return l;
}

// The six faces of a cube at `origin`: +X, -X, +Y, -Y, +Z, -Z (the order shadow_layer_for uses).
void add_cube(std::vector<ShadowLayer>& layers, dvec3 origin, int resolution, dvec3 lo, dvec3 hi) {
    static const dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const dvec3& a : axes) layers.push_back(perspective_layer(origin, a, up_for(a), 90.0, resolution, lo, hi));
}

ShadowLayer orthographic_layer(dvec3 direction, int resolution, dvec3 lo, dvec3 hi) {
    ShadowLayer l;
    l.orthographic = true;
    dvec3 centre = 0.5 * (lo + hi);
    double radius = std::max(0.5 * glm::length(hi - lo), 1e-3);
    l.view = glm::lookAtRH(centre - direction * (2.0 * radius), centre, up_for(direction));
    double half = 0, nearest = std::numeric_limits<double>::infinity(), farthest = -nearest;
    for (dvec3 c : corners(lo, hi)) {
        dvec3 e = dvec3(l.view * glm::dvec4(c, 1.0));
        half = std::max({half, std::abs(e.x), std::abs(e.y)});
        nearest = std::min(nearest, -e.z);
        farthest = std::max(farthest, -e.z);
    }
    half = std::max(half * 1.01, 1e-3);
    double margin = 0.01 * (farthest - nearest) + 1e-4;
    l.near_plane = nearest - margin;
    l.far_plane = farthest + margin;
    l.view_proj = glm::orthoRH_ZO(-half, half, -half, half, l.near_plane, l.far_plane) * l.view;
    l.texel_scale = 2.0 * half / resolution;
    return l;
}

// The half-angle of a spot's cone in degrees (180: none).
double cone_deg(const Light& light) {
    if (light.spot_form == SpotForm::smooth) return light.outer_cone_deg;
    return light.cutoff_deg;
}

} // namespace

const char* shadow_filter_name(ShadowFilter f) {
    switch (f) {
    case ShadowFilter::none:
        return "none";
    case ShadowFilter::pcf:
        return "pcf";
    case ShadowFilter::smooth:
        return "smooth";
    }
    return "?";
}

ShadowPlan plan_shadows(const Scene& scene, const std::vector<PunctualLight>& lights, dvec3 lo, dvec3 hi) {
    ShadowPlan plan;
    plan.settings = scene.render.shadows;
    plan.casters.resize(lights.size());
    if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z)) return plan; // nothing to cast or receive
    const int res = plan.settings.resolution;
    // Area lights that share one cube: the layers of each source light, made once.
    std::vector<int32_t> shared_first(scene.lights.size(), -1);
    for (size_t i = 0; i < lights.size(); ++i) {
        const PunctualLight& p = lights[i];
        const Light& source = scene.lights.at(p.source);
        if (!casts_shadows(scene, source)) continue;
        ShadowCaster& c = plan.casters[i];
        if (source.type == LightType::area && plan.settings.area == AreaShadows::shared) {
            if (shared_first[p.source] < 0) {
                shared_first[p.source] = int32_t(plan.layers.size());
                add_cube(plan.layers, source.center, res, lo, hi);
            }
            c.first_layer = shared_first[p.source];
            c.layers = 6;
            continue;
        }
        c.first_layer = int32_t(plan.layers.size());
        if (p.kind == PunctualKind::directional) {
            plan.layers.push_back(orthographic_layer(p.direction, res, lo, hi));
            c.layers = 1;
        } else if (p.kind == PunctualKind::spot && cone_deg(source) <= kMaxSpotMapDeg) {
            // The square frustum holds the cone with a margin of a few texels for the filters.
            double fov = std::min(2.0 * cone_deg(source) * (1.0 + 8.0 / res) + 0.5, 170.0);
            plan.layers.push_back(perspective_layer(p.position, p.direction, up_for(p.direction), fov, res, lo, hi));
            c.layers = 1;
        } else {
            add_cube(plan.layers, p.position, res, lo, hi);
            c.layers = 6;
        }
    }
    return plan;
}

ShadowPlan plan_frame_shadows(const Scene& scene, const std::vector<PunctualLight>& lights,
                              const std::vector<dvec3>& positions) {
    if (!scene_has_shadows(scene)) return {};
    dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const dvec3& p : positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return plan_shadows(scene, lights, lo, hi);
}

uint32_t shadow_layer_for(const ShadowPlan& plan, const ShadowCaster& caster, dvec3 P) {
    if (caster.layers != 6) return uint32_t(caster.first_layer);
    // The largest component of P - eye picks the face; ties go to x, then y (as shadow.glsl).
    const dvec3 d = P - plan.layers.at(caster.first_layer).origin, a = glm::abs(d);
    uint32_t face;
    if (a.x >= a.y && a.x >= a.z)
        face = d.x >= 0 ? 0 : 1;
    else if (a.y >= a.z)
        face = d.y >= 0 ? 2 : 3;
    else
        face = d.z >= 0 ? 4 : 5;
    return uint32_t(caster.first_layer) + face;
}

double linear_shadow_depth(const ShadowLayer& layer, double stored) {
    const double n = layer.near_plane, f = layer.far_plane;
    if (layer.orthographic) return n + stored * (f - n);
    return n * f / (f - stored * (f - n));
}

double shadow_visibility(const ShadowPlan& plan, const ShadowCaster& caster, dvec3 P, dvec3 N, dvec3 L,
                         const ShadowFetch& fetch) {
    const uint32_t index = shadow_layer_for(plan, caster, P);
    const ShadowLayer& layer = plan.layers.at(index);
    const ShadowSettings& s = plan.settings;
    const int res = s.resolution;
    const glm::dvec4 c = layer.view_proj * glm::dvec4(P, 1.0);
    if (c.w <= 0) return 1.0; // behind a perspective layer's eye: never in its map
    const double depth = linear_shadow_depth(layer, c.z / c.w);
    const double u = (c.x / c.w * 0.5 + 0.5) * res, v = (c.y / c.w * 0.5 + 0.5) * res;
    const double texel = layer.texel_scale * (layer.orthographic ? 1.0 : depth);
    const double ndl = std::max(glm::dot(N, L), 1e-6);
    const double tan_nl = std::min(std::sqrt(std::max(1.0 - ndl * ndl, 0.0)) / ndl, kMaxSlopeTan);
    const double reference = depth - texel * (s.bias + s.slope_bias * tan_nl);
    auto lit = [&](int x, int y) {
        x = std::clamp(x, 0, res - 1);
        y = std::clamp(y, 0, res - 1);
        return linear_shadow_depth(layer, fetch(index, x, y)) >= reference ? 1.0 : 0.0;
    };
    switch (s.filter) {
    case ShadowFilter::none:
        return lit(int(std::floor(u)), int(std::floor(v)));
    case ShadowFilter::pcf: {
        const int x = int(std::floor(u)), y = int(std::floor(v));
        double sum = 0;
        for (int j = -1; j <= 1; ++j)
            for (int i = -1; i <= 1; ++i) sum += lit(x + i, y + j);
        return sum / 9.0;
    }
    case ShadowFilter::smooth: {
        // Three bilinear taps per axis at -1, 0, +1 texels: weights (1-f, 1, 1, f) over 4 texels.
        const double su = u - 0.5, sv = v - 0.5;
        const int x = int(std::floor(su)) - 1, y = int(std::floor(sv)) - 1;
        const double fx = su - std::floor(su), fy = sv - std::floor(sv);
        const double wx[4] = {1.0 - fx, 1.0, 1.0, fx}, wy[4] = {1.0 - fy, 1.0, 1.0, fy};
        double sum = 0;
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) sum += wx[i] * wy[j] * lit(x + i, y + j);
        return sum / 9.0;
    }
    }
    return 1.0;
}

double shadow_map_bytes(const ShadowPlan& plan) {
    return 4.0 * double(plan.settings.resolution) * double(plan.settings.resolution) * double(plan.layers.size());
}

} // namespace glint
