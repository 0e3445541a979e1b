// Readback of a colour image into tightly packed host memory, done once and correctly:
// layout transition to TRANSFER_SRC, copy with an explicit row pitch, a transfer->host barrier,
// invalidation of non-coherent memory, and de-padding of rows.
#pragma once

#include "vk/memory.h"

namespace glint::vk {

struct ReadbackLayout {
    uint32_t width = 0, height = 0, bytes_per_pixel = 0;
    uint32_t row_pitch = 0; // bytes per row in the buffer (>= width * bytes_per_pixel)
    VkDeviceSize size() const { return VkDeviceSize(row_pitch) * height; }
};

ReadbackLayout readback_layout(const Context& ctx, uint32_t width, uint32_t height, uint32_t bytes_per_pixel);

// Records: `image` (in COLOR_ATTACHMENT_OPTIMAL after rendering) -> TRANSFER_SRC, copy into
// `buffer`, then a barrier that makes the copy visible to host reads.
void record_readback(VkCommandBuffer cmd, const Image& image, const Buffer& buffer, const ReadbackLayout& layout);

// After the submission has completed: copies the rows into `out` (width*height*bpp bytes).
void read_rows(const Context& ctx, const Buffer& buffer, const ReadbackLayout& layout, void* out);

// After the submission has completed: copies the top-left `width` x `height` pixels of the
// buffer into `out`, whose rows are `out_pitch` bytes apart (a tile into the whole image).
void read_rect(const Context& ctx, const Buffer& buffer, const ReadbackLayout& layout, uint32_t width, uint32_t height,
               void* out, size_t out_pitch);

} // namespace glint::vk
