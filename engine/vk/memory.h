// Buffers and images with their memory: small move-only owners, so an early return cannot leak.
// Everything else about them stays raw Vulkan (the handles are public).
#pragma once

#include "vk/context.h"

#include <vulkan/vulkan.h>

#include <string>

namespace glint::vk {

// Thrown by create_buffer and create_image when the device or the host is out of memory
// (VK_ERROR_OUT_OF_DEVICE_MEMORY / _HOST_MEMORY from a create, allocate, bind or map call): the
// one failure of a call that otherwise must not fail that a large but legal input can cause.
// Renderer::prepare catches it and returns a runtime Error (CLI exit 1); the owners below free
// whatever was made before the throw. Every other failing result still goes through VK_CHECK.
struct AllocationError {
    std::string message; // "vkAllocateMemory (1.0 GiB image): VK_ERROR_OUT_OF_DEVICE_MEMORY"
};

// Index of a memory type allowed by `type_bits` that has all of `required` (and, if possible,
// also `preferred`). Aborts if none: every device has host-visible memory for our uses.
uint32_t find_memory_type(const Context& ctx, uint32_t type_bits, VkMemoryPropertyFlags required,
                          VkMemoryPropertyFlags preferred = 0);

struct Buffer {
    VkDevice device = VK_NULL_HANDLE;
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    void* mapped = nullptr; // persistently mapped (all glint buffers are host visible)
    bool coherent = true;

    Buffer() = default;
    Buffer(Buffer&& o) noexcept { *this = std::move(o); }
    Buffer& operator=(Buffer&& o) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    ~Buffer() { reset(); }
    void reset();
};

// Host-visible, persistently mapped buffer. `readback` prefers HOST_CACHED memory (fast CPU
// reads); the caller invalidates non-coherent memory before reading (see readback.h).
Buffer create_buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool readback = false);
// Creates a buffer holding `size` bytes of `data`.
Buffer create_buffer_with(const Context& ctx, const void* data, VkDeviceSize size, VkBufferUsageFlags usage);

struct Image {
    VkDevice device = VK_NULL_HANDLE;
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;

    Image() = default;
    Image(Image&& o) noexcept { *this = std::move(o); }
    Image& operator=(Image&& o) noexcept;
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;
    ~Image() { reset(); }
    void reset();
};

// Device-local 2D image with `mip_levels` levels and a view of `aspect` over all of them; with
// array_layers >= 1 an array image of that many layers, and its view a 2D array view of them all.
Image create_image(const Context& ctx, VkFormat format, VkExtent2D extent, VkSampleCountFlagBits samples,
                   VkImageUsageFlags usage, VkImageAspectFlags aspect, uint32_t mip_levels = 1,
                   uint32_t array_layers = 0);

} // namespace glint::vk
