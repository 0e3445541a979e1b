#include "vk/readback.h"

#include "vk/check.h"

#include <algorithm>
#include <cstring>

namespace glint::vk {

ReadbackLayout readback_layout(const Context& ctx, uint32_t width, uint32_t height, uint32_t bpp) {
    ReadbackLayout l{width, height, bpp, 0};
    // Rows aligned as the device prefers for copies; bufferRowLength is in texels, so the pitch
    // must stay a whole number of texels.
    uint32_t align = std::max<uint32_t>(uint32_t(ctx.properties.limits.optimalBufferCopyRowPitchAlignment), 1u);
    uint32_t pitch = width * bpp;
    pitch = (pitch + align - 1) / align * align;
    while (pitch % bpp) pitch += align;
    l.row_pitch = pitch;
    return l;
}

void record_readback(VkCommandBuffer cmd, const Image& image, const Buffer& buffer, const ReadbackLayout& l) {
    VkImageMemoryBarrier2 to_src{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    to_src.srcStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    to_src.srcAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    to_src.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    to_src.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
    to_src.oldLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    to_src.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    to_src.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_src.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_src.image = image.image;
    to_src.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &to_src;
    vkCmdPipelineBarrier2(cmd, &dep);

    VkBufferImageCopy region{};
    region.bufferRowLength = l.row_pitch / l.bytes_per_pixel;
    region.bufferImageHeight = l.height;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {l.width, l.height, 1};
    vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.buffer, 1, &region);

    VkBufferMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    to_host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    to_host.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_host.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_host.buffer = buffer.buffer;
    to_host.size = VK_WHOLE_SIZE;
    VkDependencyInfo dep2{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep2.bufferMemoryBarrierCount = 1;
    dep2.pBufferMemoryBarriers = &to_host;
    vkCmdPipelineBarrier2(cmd, &dep2);
}

void read_rows(const Context& ctx, const Buffer& buffer, const ReadbackLayout& l, void* out) {
    if (!buffer.coherent) {
        VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
        range.memory = buffer.memory;
        range.size = VK_WHOLE_SIZE;
        VK_CHECK(vkInvalidateMappedMemoryRanges(ctx.device, 1, &range));
    }
    const auto* src = static_cast<const uint8_t*>(buffer.mapped);
    auto* dst = static_cast<uint8_t*>(out);
    size_t row = size_t(l.width) * l.bytes_per_pixel;
    if (row == l.row_pitch) {
        std::memcpy(dst, src, row * l.height);
        return;
    }
    for (uint32_t y = 0; y < l.height; ++y) std::memcpy(dst + y * row, src + size_t(y) * l.row_pitch, row);
}

void read_rect(const Context& ctx, const Buffer& buffer, const ReadbackLayout& l, uint32_t width, uint32_t height,
               void* out, size_t out_pitch) {
    if (!buffer.coherent) {
        VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
        range.memory = buffer.memory;
        range.size = VK_WHOLE_SIZE;
        VK_CHECK(vkInvalidateMappedMemoryRanges(ctx.device, 1, &range));
    }
    const auto* src = static_cast<const uint8_t*>(buffer.mapped);
    auto* dst = static_cast<uint8_t*>(out);
    const size_t row = size_t(std::min(width, l.width)) * l.bytes_per_pixel;
    for (uint32_t y = 0; y < std::min(height, l.height); ++y)
        std::memcpy(dst + y * out_pitch, src + size_t(y) * l.row_pitch, row);
}

} // namespace glint::vk
