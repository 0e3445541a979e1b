// What a fragment shader stores: the shaded colour through exposure, the tone map, then the clamp
// to [0,1] (the sRGB encode, when asked for, is the target format's). All three are specialization
// constants (render/spec_constants.h), so the default (0 EV, no tone map, clamp) compiles to the
// bare clamp: colour * 1.0 is exact, and 8-bit images keep their bytes. HDR targets (float images
// for EXR and PFM) skip the clamp and keep values above 1.
#ifndef GLINT_OUTPUT_TRANSFORM_GLSL
#define GLINT_OUTPUT_TRANSFORM_GLSL

#include "tone_map.glsl"

layout(constant_id = GLINT_SC_TONE_MAP) const uint TONE_MAP = GLINT_TONE_MAP_NONE;
layout(constant_id = GLINT_SC_EXPOSURE_SCALE) const float EXPOSURE_SCALE = 1.0;
layout(constant_id = GLINT_SC_HDR) const bool HDR = false;

vec3 glint_output_color(vec3 c) {
    c = glint_tone_map(c * EXPOSURE_SCALE, TONE_MAP);
    return HDR ? c : clamp(c, 0.0, 1.0);
}

#endif
