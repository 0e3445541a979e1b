#include "model/tone_map.h"

#include <algorithm>
#include <cmath>

namespace glint {

dvec3 tone_map_khr_pbr_neutral(dvec3 color) {
    const double start_compression = 0.8 - 0.04;
    const double desaturation = 0.15;
    double x = std::min(color.r, std::min(color.g, color.b));
    double offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    double peak = std::max(color.r, std::max(color.g, color.b));
    if (peak < start_compression) return color;
    const double d = 1.0 - start_compression;
    double new_peak = 1.0 - d * d / (peak + d - start_compression);
    color *= new_peak / peak;
    double g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    return glm::mix(color, dvec3(new_peak), g);
}

dvec3 tone_map_aces(dvec3 color) {
    // Rows here (C++ reads them as written), the GLSL file's columns.
    const dvec3 to_ap1[3] = {{0.59719, 0.35458, 0.04823}, {0.07600, 0.90834, 0.01566}, {0.02840, 0.13383, 0.83777}};
    const dvec3 to_srgb[3] = {
        {1.60475, -0.53108, -0.07367}, {-0.10208, 1.10813, -0.00605}, {-0.00327, -0.07276, 1.07602}};
    dvec3 v(glm::dot(to_ap1[0], color), glm::dot(to_ap1[1], color), glm::dot(to_ap1[2], color));
    dvec3 a = v * (v + 0.0245786) - 0.000090537;
    dvec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    dvec3 fit = a / b;
    dvec3 out(glm::dot(to_srgb[0], fit), glm::dot(to_srgb[1], fit), glm::dot(to_srgb[2], fit));
    return glm::clamp(out, dvec3(0.0), dvec3(1.0));
}

dvec3 tone_map(dvec3 color, ToneMap op) {
    switch (op) {
    case ToneMap::khr_pbr_neutral:
        return tone_map_khr_pbr_neutral(color);
    case ToneMap::aces:
        return tone_map_aces(color);
    case ToneMap::none:
        break;
    }
    return color;
}

float exposure_scale(double ev) { return float(std::exp2(ev)); }

dvec3 display_color(dvec3 color, const RenderSettings& r) {
    dvec3 c = tone_map(color * double(exposure_scale(r.exposure)), r.tone_map);
    return glm::clamp(c, dvec3(0.0), dvec3(1.0));
}

} // namespace glint
