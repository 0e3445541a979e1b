// What one frame will allocate and compute, estimated before anything is allocated, and the
// limits it must stay under. A scene that passes every field's limit can still ask for more than
// a machine has (16384^2 with 4x MSAA is 10 GiB of attachments); prepare() refuses such a scene
// up front with an input error (CLI exit 2) that names what is too big, instead of letting a
// Vulkan allocation fail halfway.
#pragma once

#include "render/frame_data.h"

#include <glint/result.h>
#include <glint/scene.h>

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

namespace glint {

// The limits, and why:
// - Device memory for one frame: 6 GiB. The largest single-sample 8-bit frame (16384^2: colour,
//   depth and readback, 3 GiB) fits with room for meshes; 4x MSAA at that size (10 GiB) or a
//   float target at it (9 GiB) does not. lavapipe's "device" memory is the host's RAM, shared with
//   the CPU-side copies of the same data, and CI machines have 7 GiB or more. Also at most 3/4 of
//   the largest device-local heap the device reports, for a device with less.
// - Light evaluations: 2^38 (~2.7e11). The shading work of one frame: per pixel (x MSAA samples)
//   for Phong, per vertex for Gouraud, per polygon for flat, times the point lights after area
//   lights are expanded. lavapipe evaluates on the order of 1e9 a second on 2 cores, so this
//   bounds a frame at minutes, not hours.
inline constexpr uint64_t max_frame_device_bytes = uint64_t(6) << 30;
inline constexpr uint64_t max_light_evaluations = uint64_t(1) << 38;

struct FrameFootprint {
    uint64_t color = 0;      // resolved (or single-sample) colour target
    uint64_t msaa_color = 0; // the multisampled colour target (msaa 4)
    uint64_t depth = 0;      // D32, with the colour's sample count
    uint64_t readback = 0;   // host-visible copy of the colour target
    uint64_t meshes = 0;     // vertex and index buffers
    uint64_t other = 0;      // lights, materials
    uint64_t light_evaluations = 0;

    uint64_t device_bytes() const { return color + msaa_color + depth + readback + meshes + other; }
};

FrameFootprint estimate_frame(const Scene& scene, const FrameData& data, bool float_target);

// Ok, or an input error starting with the scene's source that lists the footprint's parts.
// `device_heap_bytes` is the largest device-local heap (0: unknown, only the fixed limit applies).
Status check_frame_budget(const Scene& scene, const FrameFootprint& footprint, uint64_t device_heap_bytes);

// The size of the largest DEVICE_LOCAL heap (lavapipe: the host's memory), 0 when none.
uint64_t largest_device_local_heap(const VkPhysicalDeviceMemoryProperties& memory);

// "1.5 GiB", "320 MiB", "12 KiB": for the messages.
std::string format_bytes(uint64_t bytes);

} // namespace glint
