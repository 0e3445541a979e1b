// Runs a test compute shader on the device: binding 0 a read-only storage buffer of inputs,
// binding 1 a storage buffer of one vec4 result per case, the case count as a 4-byte push
// constant, 64 invocations per group. For the harnesses that hold GLSL against its C++ twin
// (shaders/*_test.comp.glsl; tests/lighting_gpu_test.cpp, tests/tone_map_gpu_test.cpp).
#pragma once

#include "render/gpu_types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace glint::test {

// `count` cases of `input_bytes / count` bytes each. Adds a test failure (and returns nothing)
// when there is no device; a validation message fails the calling test too.
std::vector<gpu::vec4> run_compute(const uint32_t* spirv, size_t spirv_bytes, const void* inputs, size_t input_bytes,
                                   uint32_t count);

} // namespace glint::test
