// The output transform in C++ (double precision): exposure, tone map, clamp. The reference twin of
// shaders/tone_map.glsl and shaders/output_transform.glsl, same formulas in the same order;
// tests/tone_map_gpu_test.cpp holds the operators together. The CPU images that are compared with
// the GPU's (ground truth, pipeline reference) go through display_color, so an error is measured
// after the tone map, on what a viewer sees.
#pragma once

#include <glint/scene.h>

#include <initializer_list>
#include <utility>

namespace glint {

// The operator alone, on linear colour (>= 0 expected); none is the identity.
dvec3 tone_map(dvec3 color, ToneMap op);
dvec3 tone_map_khr_pbr_neutral(dvec3 color);
dvec3 tone_map_aces(dvec3 color);

// 2^ev as the shaders get it (a float specialization constant; exactly 1 for 0 EV).
float exposure_scale(double ev);

// What a pixel stores: tone_map(color * 2^exposure), clamped to [0,1] (the sRGB encode is the
// image writer's). With 0 EV and none this is exactly clamp(color, 0, 1).
dvec3 display_color(dvec3 color, const RenderSettings& r);

// The names as scene files (render.tone_map), flags (--tone-map) and reports spell them. The one
// table: parsers take it as their choices, writers call tone_map_name().
inline constexpr std::initializer_list<std::pair<const char*, ToneMap>> tone_map_names = {
    {"none", ToneMap::none}, {"khr-pbr-neutral", ToneMap::khr_pbr_neutral}, {"aces", ToneMap::aces}};

constexpr const char* tone_map_name(ToneMap op) {
    for (const auto& [name, value] : tone_map_names)
        if (value == op) return name;
    return "?";
}

inline constexpr double kMaxExposure = 32.0; // |EV| beyond this is an input error

} // namespace glint
