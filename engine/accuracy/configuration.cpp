#include "accuracy/configuration.h"

#include "model/punctual.h"
#include "model/shadow_maps.h"
#include "scene/world.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <type_traits>

namespace glint {

Scene apply_configuration(const Scene& scene, const Configuration& c) {
    Scene s = scene;
    set_scene_shading(s, c.shading);
    if (c.tessellation > 0)
        for (Object& o : s.objects) o.shape = retessellate(o.shape, c.tessellation);
    if (c.area_samples > 0) s.render.area_samples = c.area_samples;
    if (c.shadow_resolution > 0) s.render.shadows.resolution = c.shadow_resolution;
    if (c.shadow_filter >= 0) s.render.shadows.filter = ShadowFilter(c.shadow_filter);
    if (c.shadow_bias >= 0) s.render.shadows.bias = c.shadow_bias;
    return s;
}

std::string shading_summary(const Scene& scene) {
    int count[3] = {0, 0, 0};
    for (const Object& o : scene.objects) ++count[int(shading_of(scene, o))];
    int modes = (count[0] > 0) + (count[1] > 0) + (count[2] > 0);
    if (modes <= 1) {
        for (Shading s : {Shading::flat, Shading::gouraud, Shading::phong})
            if (count[int(s)] > 0) return shading_name(s);
        return shading_name(scene.render.shading);
    }
    std::string out = "mixed (";
    for (Shading s : {Shading::flat, Shading::gouraud, Shading::phong})
        if (count[int(s)] > 0)
            out += (out.size() > 7 ? ", " : "") + std::to_string(count[int(s)]) + " " + shading_name(s);
    return out + ")";
}

std::string configuration_label(const Configuration& c) {
    std::string s(1, char(std::toupper(shading_name(c.shading)[0])));
    s += c.tessellation > 0 ? std::to_string(c.tessellation) : "-";
    if (c.area_samples > 0) s += " s" + std::to_string(c.area_samples);
    if (c.shadow_resolution > 0) s += " r" + std::to_string(c.shadow_resolution);
    if (c.shadow_filter >= 0) s += std::string(" ") + shadow_filter_name(ShadowFilter(c.shadow_filter));
    if (c.shadow_bias >= 0) {
        char b[32];
        std::snprintf(b, sizeof b, " b%g", c.shadow_bias);
        s += b;
    }
    return s;
}

namespace {

ShadowLayerCount count_layers(const Scene& s, const WorldMesh& w) {
    ShadowLayerCount n;
    if (!scene_has_shadows(s)) return n;
    dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const dvec3& p : w.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    ShadowPlan plan = plan_shadows(s, punctual_lights(s.lights, s.render.area_samples), lo, hi);
    n.layers = int(plan.layers.size());
    for (const ShadowCaster& c : plan.casters) n.casting_lights += c.first_layer >= 0;
    return n;
}

int filter_taps(ShadowFilter f) {
    switch (f) {
    case ShadowFilter::none:
        return 1;
    case ShadowFilter::pcf:
        return 9;
    case ShadowFilter::smooth:
        return 16;
    }
    return 1;
}

double shadow_work_of(const Scene& s, const WorldMesh& w, double evaluations_per_light) {
    return shadow_pass_work(count_layers(s, w), s.render.shadows.resolution, s.render.shadows.filter,
                            double(w.triangle_count()), evaluations_per_light);
}

double evaluation_points(const Scene& s, const WorldMesh& w, double covered_pixels) {
    switch (s.render.shading) {
    case Shading::flat:
        return 3.0 * double(w.triangle_count());
    case Shading::gouraud:
        return double(w.positions.size());
    case Shading::phong:
        return covered_pixels;
    }
    return covered_pixels;
}

} // namespace

double shadow_pass_work(const ShadowLayerCount& n, int resolution, ShadowFilter filter, double triangles,
                        double evaluations_per_light) {
    if (n.layers == 0) return 0;
    const double texels = double(resolution) * double(resolution);
    return double(n.layers) * (kShadowTexel * texels + kShadowTriangle * triangles) +
           (kShadowLookup + kShadowTap * filter_taps(filter)) * double(n.casting_lights) * evaluations_per_light;
}

ShadowLayerCount count_shadow_layers(const Scene& s) { return count_layers(s, build_world(s)); }

double shadow_work(const Scene& s, double covered_pixels) {
    if (!scene_has_shadows(s)) return 0;
    WorldMesh w = build_world(s);
    return shadow_work_of(s, w, evaluation_points(s, w, covered_pixels));
}

double work_estimate(const Scene& s, double covered_pixels) {
    WorldMesh w = build_world(s);
    double lights = double(count_kinds(punctual_lights(s.lights, s.render.area_samples)).total());
    double evaluations = evaluation_points(s, w, covered_pixels);
    return evaluations * std::max(lights, 1.0) + 0.1 * covered_pixels + double(w.triangle_count()) +
           shadow_work_of(s, w, evaluations);
}

} // namespace glint
