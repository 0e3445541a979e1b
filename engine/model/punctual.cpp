#include "model/punctual.h"

#include "scene/area_light.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glint {

namespace {

double cos_deg(double deg) { return std::cos(deg * std::numbers::pi / 180.0); }

PunctualLight base_of(const Light& light) {
    PunctualLight p;
    p.position = light.position;
    double len = glm::length(light.direction);
    p.direction = len > 0 ? light.direction / len : dvec3(0, -1, 0);
    p.ambient = light.ambient;
    p.diffuse = light.diffuse;
    p.specular = light.specular;
    p.attenuation = light.attenuation;
    p.range = light.range;
    return p;
}

} // namespace

std::vector<PunctualLight> punctual_lights(const std::vector<Light>& lights, int area_override) {
    std::vector<PunctualLight> out;
    for (const Light& light : lights) {
        PunctualLight p = base_of(light);
        p.source = uint32_t(&light - lights.data());
        switch (light.type) {
        case LightType::directional:
            p.kind = PunctualKind::directional;
            out.push_back(p);
            break;
        case LightType::point:
            p.kind = PunctualKind::point;
            out.push_back(p);
            break;
        case LightType::spot:
            p.kind = PunctualKind::spot;
            p.spot_form = light.spot_form;
            if (light.spot_form == SpotForm::gl) {
                if (light.cutoff_deg >= 180.0) {
                    p.kind = PunctualKind::point; // GL: cutoff 180 has no cone at all
                } else {
                    p.cos_cutoff = cos_deg(light.cutoff_deg);
                    p.exponent = light.exponent;
                }
            } else {
                // KHR_lights_punctual's reference implementation of the smooth cone.
                double cos_outer = cos_deg(light.outer_cone_deg);
                double cos_inner = cos_deg(light.inner_cone_deg);
                p.smooth_scale = 1.0 / std::max(0.001, cos_inner - cos_outer);
                p.smooth_offset = -cos_outer * p.smooth_scale;
            }
            out.push_back(p);
            break;
        case LightType::area: {
            std::vector<dvec3> samples = area_light_samples(light, area_override);
            double share = 1.0 / double(samples.size());
            p.kind = PunctualKind::point;
            p.ambient *= share;
            p.diffuse *= share;
            p.specular *= share;
            for (const dvec3& s : samples) {
                p.position = s;
                out.push_back(p);
            }
            break;
        }
        }
    }
    std::stable_sort(out.begin(), out.end(), [](const PunctualLight& a, const PunctualLight& b) {
        return uint32_t(a.kind) < uint32_t(b.kind);
    });
    return out;
}

PunctualCounts count_kinds(const std::vector<PunctualLight>& lights) {
    PunctualCounts c;
    for (const PunctualLight& l : lights) {
        if (l.kind == PunctualKind::directional)
            ++c.directional;
        else if (l.kind == PunctualKind::point)
            ++c.point;
        else
            ++c.spot;
    }
    return c;
}

} // namespace glint
