// Tone map operators: linear scene colour (Rec. 709 primaries, >= 0) in, display-referred linear
// colour out, before the sRGB encode. Self-contained like lighting.glsl (it needs only
// glint_shared.h beside it) and declares no bindings, so another engine can include it as is.
//
//   khr-pbr-neutral  Khronos PBR Neutral (KhronosGroup/ToneMapping, PBR_Neutral): the identity
//                    (less a small offset near black) up to 0.76, then the peak channel rolls off
//                    towards 1 and the colour desaturates towards white as it does. The default
//                    of the Khronos glTF Sample Viewer. Output in [0, 1].
//   aces             ACES RRT+ODT for sRGB as Stephen Hill's fit (the Sample Viewer's "ACES Hill"):
//                    sRGB -> AP1 (with the RRT's saturation), the rational fit, back to sRGB, then
//                    clamped to [0, 1]. The Sample Viewer's "exposure boost" variant is this at
//                    --exposure log2(1/0.6) = +0.737.
//
// The C++ twin is engine/model/tone_map.cpp (double precision); tests/tone_map_gpu_test.cpp holds
// the two together.
#ifndef GLINT_TONE_MAP_GLSL
#define GLINT_TONE_MAP_GLSL

#include "glint_shared.h"

vec3 glint_tone_map_khr_pbr_neutral(vec3 color) {
    const float start_compression = 0.8 - 0.04;
    const float desaturation = 0.15;
    // Near black, a quadratic toe takes off at most 0.04 (what a 4% specular floor adds).
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < start_compression) return color;
    // Above the knee the peak goes to 1 - d^2 / (peak + d - knee): continuous with slope 1 at the
    // knee, 1 only at infinity.
    const float d = 1.0 - start_compression;
    float new_peak = 1.0 - d * d / (peak + d - start_compression);
    color *= new_peak / peak;
    // The more the peak was compressed, the closer to grey of the same peak.
    float g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    return mix(color, vec3(new_peak), g);
}

vec3 glint_tone_map_aces(vec3 color) {
    // Columns of the matrices (GLSL is column-major): sRGB -> AP1 with the RRT's saturation, and
    // the ODT's saturation -> sRGB, as in Hill's BakingLab ACES.hlsl.
    const mat3 to_ap1 = mat3(0.59719, 0.07600, 0.02840,
                             0.35458, 0.90834, 0.13383,
                             0.04823, 0.01566, 0.83777);
    const mat3 to_srgb = mat3(1.60475, -0.10208, -0.00327,
                              -0.53108, 1.10813, -0.07276,
                              -0.07367, -0.00605, 1.07602);
    vec3 v = to_ap1 * color;
    vec3 a = v * (v + 0.0245786) - 0.000090537;
    vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return clamp(to_srgb * (a / b), 0.0, 1.0);
}

// op: GLINT_TONE_MAP_*; anything else is the identity.
vec3 glint_tone_map(vec3 color, uint op) {
    if (op == GLINT_TONE_MAP_KHR_PBR_NEUTRAL) return glint_tone_map_khr_pbr_neutral(color);
    if (op == GLINT_TONE_MAP_ACES) return glint_tone_map_aces(color);
    return color;
}

#endif
