#include "render/shadow_pass.h"

#include "render/gpu_types.h"
#include "vk/check.h"
#include "vk/pipeline.h"

#include <glint_spirv/shadow_vert.h>

namespace glint {

namespace {

constexpr VkFormat kShadowFormat = VK_FORMAT_D32_SFLOAT;

// From whatever the layer held (or undefined) to `layout`, after the stages that used it.
void depth_barrier(VkCommandBuffer cmd, VkImage image, uint32_t layers, VkImageLayout from, VkImageLayout to,
                   VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                   VkAccessFlags2 dst_access) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = src_stage;
    b.srcAccessMask = src_access;
    b.dstStageMask = dst_stage;
    b.dstAccessMask = dst_access;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, layers};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

constexpr VkPipelineStageFlags2 kShaderStages =
    VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags2 kDepthStages =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kDepthAccess =
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;

gpu::GlintShadowLayer pack_layer(const ShadowLayer& l) {
    gpu::GlintShadowLayer g{};
    g.view_proj = gpu::mat4(l.view_proj);
    g.params = gpu::vec4(float(l.near_plane), float(l.far_plane), float(l.texel_scale), l.orthographic ? 1.0f : 0.0f);
    g.eye = gpu::vec4(float(l.origin.x), float(l.origin.y), float(l.origin.z), 0.0f);
    return g;
}

} // namespace

ShadowPass::ShadowPass(vk::Context& ctx, VkPipelineCache cache) : ctx_(ctx), cache_(cache) {

    // Nearest texels, read with texelFetch: the shaders compare and filter themselves.
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = si.minFilter = VK_FILTER_NEAREST;
    si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VK_CHECK(vkCreateSampler(ctx.device, &si, nullptr, &sampler_));

    dummy_ =
        vk::create_image(ctx, kShadowFormat, {1, 1}, VK_SAMPLE_COUNT_1_BIT,
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_DEPTH_BIT, 1, 1);
    vk::submit_and_wait(ctx, [&](VkCommandBuffer cmd) {
        depth_barrier(cmd, dummy_.image, 1, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkClearDepthStencilValue one{1.0f, 0};
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
        vkCmdClearDepthStencilImage(cmd, dummy_.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &one, 1, &range);
        depth_barrier(cmd, dummy_.image, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                      VK_ACCESS_2_TRANSFER_WRITE_BIT, kShaderStages, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    const gpu::GlintShadowLayer none{};
    dummy_layer_ = vk::create_buffer_with(ctx, &none, sizeof none, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
}

ShadowPass::~ShadowPass() {
    VkDevice d = ctx_.device;
    destroy_views();
    vkDestroySampler(d, sampler_, nullptr);
    vkDestroyPipeline(d, pipeline_, nullptr);
    vkDestroyPipelineLayout(d, layout_, nullptr);
    vkDestroyShaderModule(d, vertex_, nullptr);
}

void ShadowPass::destroy_views() {
    for (VkImageView v : layer_views_) vkDestroyImageView(ctx_.device, v, nullptr);
    layer_views_.clear();
}

void ShadowPass::prepare(const ShadowPlan& plan, const WorldMesh& world) {
    const uint32_t count = uint32_t(plan.layers.size());
    const uint32_t res = count ? uint32_t(plan.settings.resolution) : 0;
    view_proj_.clear();
    for (const ShadowLayer& l : plan.layers) view_proj_.push_back(gpu::mat4(l.view_proj));
    positions_.reset();
    indices_.reset();
    layer_data_.reset();
    index_count_ = 0;
    if (count != layer_count_ || res != resolution_) {
        destroy_views();
        array_.reset();
        layer_count_ = resolution_ = 0;
    }
    if (count == 0) return;
    if (!pipeline_) { // on first use: scenes without shadows never build it
        vertex_ = vk::create_shader_module(ctx_, shadow_vert_spv, shadow_vert_spv_size);
        VkPushConstantRange pc{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(gpu::mat4)};
        VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        li.pushConstantRangeCount = 1;
        li.pPushConstantRanges = &pc;
        VK_CHECK(vkCreatePipelineLayout(ctx_.device, &li, nullptr, &layout_));
        vk::GraphicsPipelineDesc d;
        d.vertex = vertex_;
        d.layout = layout_;
        d.bindings.push_back({0, 3 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX});
        d.attributes.push_back({0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0});
        d.depth_format = kShadowFormat;
        pipeline_ = vk::create_graphics_pipeline(ctx_, cache_, d);
    }
    std::vector<float> xyz;
    xyz.reserve(world.positions.size() * 3);
    for (const dvec3& p : world.positions) {
        xyz.push_back(float(p.x));
        xyz.push_back(float(p.y));
        xyz.push_back(float(p.z));
    }
    if (!xyz.empty() && !world.triangles.empty()) {
        positions_ =
            vk::create_buffer_with(ctx_, xyz.data(), xyz.size() * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        indices_ = vk::create_buffer_with(ctx_, world.triangles.data(), world.triangles.size() * sizeof(uint32_t),
                                          VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
        index_count_ = uint32_t(world.triangles.size());
    }
    std::vector<gpu::GlintShadowLayer> packed;
    for (const ShadowLayer& l : plan.layers) packed.push_back(pack_layer(l));
    layer_data_ = vk::create_buffer_with(ctx_, packed.data(), packed.size() * sizeof(gpu::GlintShadowLayer),
                                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    if (!array_.image) {
        array_ = vk::create_image(ctx_, kShadowFormat, {res, res}, VK_SAMPLE_COUNT_1_BIT,
                                  VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                  VK_IMAGE_ASPECT_DEPTH_BIT, 1, count);
        for (uint32_t i = 0; i < count; ++i) {
            VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
            vi.image = array_.image;
            vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
            vi.format = kShadowFormat;
            vi.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, i, 1};
            VkImageView v = VK_NULL_HANDLE;
            VK_CHECK(vkCreateImageView(ctx_.device, &vi, nullptr, &v));
            layer_views_.push_back(v);
        }
        layer_count_ = count;
        resolution_ = res;
    }
}

void ShadowPass::record(VkCommandBuffer cmd) {
    if (!active()) return;
    // The previous frame's reads finish before the layers are cleared and drawn again.
    depth_barrier(cmd, array_.image, layer_count_, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                  kShaderStages, 0, kDepthStages, kDepthAccess);
    const VkViewport vp{0.0f, 0.0f, float(resolution_), float(resolution_), 0.0f, 1.0f};
    const VkRect2D all{{0, 0}, {resolution_, resolution_}};
    for (uint32_t i = 0; i < layer_count_; ++i) {
        VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depth.imageView = layer_views_[i];
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        depth.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
        ri.renderArea = all;
        ri.layerCount = 1;
        ri.pDepthAttachment = &depth;
        vkCmdBeginRendering(cmd, &ri);
        if (index_count_ > 0) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
            vkCmdSetViewport(cmd, 0, 1, &vp);
            vkCmdSetScissor(cmd, 0, 1, &all);
            VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(cmd, 0, 1, &positions_.buffer, &offset);
            vkCmdBindIndexBuffer(cmd, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
            vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(gpu::mat4), &view_proj_[i]);
            vkCmdDrawIndexed(cmd, index_count_, 1, 0, 0, 0);
        }
        vkCmdEndRendering(cmd);
    }
    depth_barrier(cmd, array_.image, layer_count_, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kDepthStages, kDepthAccess, kShaderStages,
                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

VkDescriptorImageInfo ShadowPass::maps() const {
    return {sampler_, active() ? array_.view : dummy_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
}

VkDescriptorBufferInfo ShadowPass::layers() const {
    return {active() ? layer_data_.buffer : dummy_layer_.buffer, 0, VK_WHOLE_SIZE};
}

} // namespace glint
