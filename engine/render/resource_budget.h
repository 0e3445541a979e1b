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
// - No single target or buffer larger than the device can allocate at once
//   (maxMemoryAllocationSize, and the heap it comes from): lavapipe (Mesa 22.3) says 2 GiB for
//   both, so 16384^2 with 4x MSAA (a 4 GiB colour target) or a 16384^2 float target (4 GiB) is
//   refused; that is where the scene failed in vkBindImageMemory.
// - Device memory for one frame in all: 6 GiB. lavapipe's "device" memory is the host's RAM,
//   shared with the CPU-side copies of the same data, and CI machines have 7 GiB or more. The
//   largest single-sample 8-bit frame (16384^2: colour, depth and readback, 3 GiB) fits with room
//   for meshes.
// - Light evaluations: 2^38 (~2.7e11). The shading work of one frame: per pixel (x MSAA samples)
//   for Phong, per vertex for Gouraud, per polygon for flat, times the point lights after area
//   lights are expanded. lavapipe evaluates on the order of 1e9 a second on 2 cores, so this
//   bounds a frame at minutes, not hours.
// - The image itself (host memory, what the caller gets back and encodes): 2 GiB, a 16384^2 RGBA8
//   image (1 GiB) or a float one up to 11585^2. Encoding makes a copy of about the same size.
// - Tiles: when a whole frame's targets do not fit (the first two limits), the frame is drawn in
//   square tiles of 4096, 2048, ... 256 pixels, the largest that fits, into targets of that size,
//   the viewport staying the whole image's, shifted. So 16384^2 with 4x MSAA renders, in 4096^2
//   tiles. A tiled frame matches one pass to 1/255 in a few values per 10^5 (lavapipe re-rounds an
//   interpolated value now and then when the framebuffer's origin moves), which is why glint tiles
//   only what one pass cannot draw.
inline constexpr uint64_t max_frame_device_bytes = uint64_t(6) << 30;
inline constexpr uint64_t max_image_bytes = uint64_t(2) << 30;
inline constexpr uint64_t max_light_evaluations = uint64_t(1) << 38;

struct FrameFootprint {
    uint64_t color = 0;          // resolved (or single-sample) colour target
    uint64_t msaa_color = 0;     // the multisampled colour target (msaa 4)
    uint64_t depth = 0;          // D32, with the colour's sample count
    uint64_t readback = 0;       // host-visible copy of the colour target
    uint64_t image = 0;          // the whole image in host memory (not device memory)
    uint64_t meshes = 0;         // vertex and index buffers
    uint64_t largest_buffer = 0; // the larger of the vertex and the index buffer
    uint64_t other = 0;          // lights, materials, surfaces, texture coordinates
    uint64_t textures = 0;       // texture images with their mip levels (at most 4/3 of level 0)
    uint64_t largest_texture = 0;
    uint64_t light_evaluations = 0;

    uint64_t device_bytes() const { return color + msaa_color + depth + readback + meshes + other + textures; }
};

// Targets sized for tiles of at most tile x tile pixels (0: the whole image).
FrameFootprint estimate_frame(const Scene& scene, const FrameData& data, bool float_target, uint32_t tile = 0);

// What the device can give: 0 where unknown (then only the fixed limits apply).
struct DeviceMemoryLimits {
    uint64_t largest_heap = 0;          // the largest DEVICE_LOCAL heap
    uint64_t max_allocation = 0;        // VkPhysicalDeviceMaintenance3Properties::maxMemoryAllocationSize
    uint64_t single_allocation() const; // the smaller of the two that are known
};
DeviceMemoryLimits device_memory_limits(VkPhysicalDevice physical, const VkPhysicalDeviceMemoryProperties& memory);

// Ok, or an input error starting with the scene's source that says which part is too big.
Status check_frame_budget(const Scene& scene, const FrameFootprint& footprint, const DeviceMemoryLimits& device);

// How a frame is split: tiles of `tile` pixels a side (the last row and column may be cut), or
// one pass when `tile` covers the image.
struct TilePlan {
    uint32_t tile = 0;
    uint32_t columns = 1, rows = 1;
    uint32_t count() const { return columns * rows; }
};
// The whole image when its footprint passes check_frame_budget, else the largest tile (4096,
// 2048, ..., 256) whose footprint does; `max_tile` > 0 caps the side (rounded down to a multiple of
// 64, at least 64). The Status is the budget check of the plan chosen (the smallest tile's when
// none passes), so a frame too large even in tiles is refused with its reason.
Result<TilePlan> plan_tiles(const Scene& scene, const FrameData& data, bool float_target,
                            const DeviceMemoryLimits& device, uint32_t max_tile);

// "1.5 GiB", "320 MiB", "12 KiB": for the messages.
std::string format_bytes(uint64_t bytes);

} // namespace glint
