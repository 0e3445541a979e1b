#version 460
#extension GL_GOOGLE_include_directive : require
// Test harness: one tone map evaluation per invocation, so tests can hold the GLSL operators
// against the C++ reference (tests/tone_map_gpu_test.cpp).
#include "tone_map.glsl"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Inputs { vec4 inputs[]; };   // rgb colour; w = op
layout(set = 0, binding = 1, std430) writeonly buffer Results { vec4 results[]; };
layout(push_constant) uniform Count { uint count; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= count) return;
    vec4 in_ = inputs[i];
    results[i] = vec4(glint_tone_map(in_.rgb, uint(in_.w)), 0.0);
}
