#include "vk/memory.h"

#include "vk/check.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace glint::vk {

namespace {

// VK_CHECK, except that running out of memory throws AllocationError (see memory.h).
void check_allocation(VkResult result, const char* call, VkDeviceSize bytes, const char* what, const char* file,
                      int line) {
    if (result == VK_SUCCESS) return;
    if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY) {
        char size[64];
        std::snprintf(size, sizeof size, "%.1f MiB", double(bytes) / double(1 << 20));
        throw AllocationError{std::string("out of memory: ") + call + " for a " + size + " " + what + " failed with " +
                              result_name(result)};
    }
    check_failed(call, file, line, result);
}

#define VK_ALLOC_CHECK(call, bytes, what) check_allocation((call), #call, (bytes), (what), __FILE__, __LINE__)

} // namespace

uint32_t find_memory_type(const Context& ctx, uint32_t type_bits, VkMemoryPropertyFlags required,
                          VkMemoryPropertyFlags preferred) {
    for (int pass = 0; pass < 2; ++pass) {
        VkMemoryPropertyFlags want = pass == 0 ? (required | preferred) : required;
        for (uint32_t i = 0; i < ctx.memory.memoryTypeCount; ++i)
            if ((type_bits & (1u << i)) && (ctx.memory.memoryTypes[i].propertyFlags & want) == want) return i;
    }
    std::fprintf(stderr, "glint: internal error: no memory type with flags 0x%x\n", unsigned(required));
    std::abort();
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
    if (this != &o) {
        reset();
        device = std::exchange(o.device, VK_NULL_HANDLE);
        buffer = std::exchange(o.buffer, VK_NULL_HANDLE);
        memory = std::exchange(o.memory, VK_NULL_HANDLE);
        size = std::exchange(o.size, 0);
        mapped = std::exchange(o.mapped, nullptr);
        coherent = o.coherent;
    }
    return *this;
}

void Buffer::reset() {
    if (!device) return;
    if (buffer) vkDestroyBuffer(device, buffer, nullptr);
    if (memory) vkFreeMemory(device, memory, nullptr); // unmaps implicitly
    device = VK_NULL_HANDLE;
    buffer = VK_NULL_HANDLE;
    memory = VK_NULL_HANDLE;
    mapped = nullptr;
    size = 0;
}

Buffer create_buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool readback) {
    Buffer b;
    b.device = ctx.device;
    b.size = size;
    VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    ci.size = size;
    ci.usage = usage;
    ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_ALLOC_CHECK(vkCreateBuffer(ctx.device, &ci, nullptr, &b.buffer), size, "buffer");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device, b.buffer, &req);
    VkMemoryPropertyFlags preferred =
        readback ? VK_MEMORY_PROPERTY_HOST_CACHED_BIT : VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    uint32_t type = find_memory_type(ctx, req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, preferred);
    b.coherent = (ctx.memory.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = type;
    VK_ALLOC_CHECK(vkAllocateMemory(ctx.device, &ai, nullptr, &b.memory), req.size, "buffer");
    VK_ALLOC_CHECK(vkBindBufferMemory(ctx.device, b.buffer, b.memory, 0), req.size, "buffer");
    VK_ALLOC_CHECK(vkMapMemory(ctx.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), req.size, "buffer");
    return b;
}

Buffer create_buffer_with(const Context& ctx, const void* data, VkDeviceSize size, VkBufferUsageFlags usage) {
    // Zero-sized buffers are invalid in Vulkan; keep a minimal one so bindings stay valid.
    VkDeviceSize alloc = size > 0 ? size : 16;
    Buffer b = create_buffer(ctx, alloc, usage);
    if (size > 0)
        std::memcpy(b.mapped, data, size_t(size));
    else
        std::memset(b.mapped, 0, size_t(alloc));
    if (!b.coherent) {
        VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
        range.memory = b.memory;
        range.size = VK_WHOLE_SIZE;
        VK_CHECK(vkFlushMappedMemoryRanges(ctx.device, 1, &range));
    }
    return b;
}

Image& Image::operator=(Image&& o) noexcept {
    if (this != &o) {
        reset();
        device = std::exchange(o.device, VK_NULL_HANDLE);
        image = std::exchange(o.image, VK_NULL_HANDLE);
        memory = std::exchange(o.memory, VK_NULL_HANDLE);
        view = std::exchange(o.view, VK_NULL_HANDLE);
        format = o.format;
        extent = o.extent;
        samples = o.samples;
    }
    return *this;
}

void Image::reset() {
    if (!device) return;
    if (view) vkDestroyImageView(device, view, nullptr);
    if (image) vkDestroyImage(device, image, nullptr);
    if (memory) vkFreeMemory(device, memory, nullptr);
    device = VK_NULL_HANDLE;
    image = VK_NULL_HANDLE;
    memory = VK_NULL_HANDLE;
    view = VK_NULL_HANDLE;
}

Image create_image(const Context& ctx, VkFormat format, VkExtent2D extent, VkSampleCountFlagBits samples,
                   VkImageUsageFlags usage, VkImageAspectFlags aspect, uint32_t mip_levels, uint32_t array_layers) {
    Image img;
    img.device = ctx.device;
    img.format = format;
    img.extent = extent;
    img.samples = samples;
    VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    ci.imageType = VK_IMAGE_TYPE_2D;
    ci.format = format;
    ci.extent = {extent.width, extent.height, 1};
    ci.mipLevels = mip_levels;
    ci.arrayLayers = std::max(array_layers, 1u);
    ci.samples = samples;
    ci.tiling = VK_IMAGE_TILING_OPTIMAL;
    ci.usage = usage;
    ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VK_ALLOC_CHECK(vkCreateImage(ctx.device, &ci, nullptr, &img.image),
                   VkDeviceSize(extent.width) * extent.height * std::max(array_layers, 1u), "image");
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(ctx.device, img.image, &req);
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = find_memory_type(ctx, req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    VK_ALLOC_CHECK(vkAllocateMemory(ctx.device, &ai, nullptr, &img.memory), req.size, "image");
    VK_ALLOC_CHECK(vkBindImageMemory(ctx.device, img.image, img.memory, 0), req.size, "image");
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = img.image;
    vi.viewType = array_layers >= 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    vi.format = format;
    vi.subresourceRange = {aspect, 0, mip_levels, 0, std::max(array_layers, 1u)};
    VK_CHECK(vkCreateImageView(ctx.device, &vi, nullptr, &img.view));
    return img;
}

} // namespace glint::vk
