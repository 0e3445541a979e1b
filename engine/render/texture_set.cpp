#include "render/texture_set.h"

#include "render/gpu_types.h"
#include "render/texture_mips.h"
#include "vk/check.h"

#include <algorithm>
#include <cstring>

namespace glint {

namespace {

VkFilter filter(TextureFilter f) { return f == TextureFilter::nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

VkSamplerAddressMode address(TextureWrap w) {
    switch (w) {
    case TextureWrap::repeat:
        return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    case TextureWrap::clamp_to_edge:
        return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case TextureWrap::mirrored_repeat:
        return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    }
    return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

VkSampler create_sampler(VkDevice device, const Sampler& s) {
    VkSamplerCreateInfo ci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    ci.magFilter = filter(s.mag);
    ci.minFilter = filter(s.min);
    ci.mipmapMode =
        s.mipmaps && s.mip == TextureFilter::linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    ci.addressModeU = address(s.wrap_s);
    ci.addressModeV = address(s.wrap_t);
    ci.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    ci.minLod = 0.0f;
    // Without mipmaps GL samples level 0 with the min filter. Vulkan picks mag or min from the
    // clamped LOD, so maxLod 0 would always magnify; 0.25 keeps minification on level 0 (what
    // ANGLE does for the same case).
    ci.maxLod = s.mipmaps ? VK_LOD_CLAMP_NONE : 0.25f;
    VkSampler sampler = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSampler(device, &ci, nullptr, &sampler));
    return sampler;
}

// Uploads `levels` into `image` (all levels, TRANSFER_DST) and leaves it SHADER_READ_ONLY.
void upload_levels(vk::Context& ctx, const std::vector<std::pair<const vk::Image*, std::vector<MipLevel>>>& jobs) {
    VkDeviceSize total = 0;
    for (const auto& job : jobs)
        for (const MipLevel& l : job.second) total += l.rgba.size();
    vk::Buffer staging = vk::create_buffer(ctx, std::max<VkDeviceSize>(total, 4), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    VkDeviceSize at = 0;
    for (const auto& job : jobs)
        for (const MipLevel& l : job.second) {
            std::memcpy(static_cast<uint8_t*>(staging.mapped) + at, l.rgba.data(), l.rgba.size());
            at += l.rgba.size();
        }
    if (!staging.coherent) {
        VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
        range.memory = staging.memory;
        range.size = VK_WHOLE_SIZE;
        VK_CHECK(vkFlushMappedMemoryRanges(ctx.device, 1, &range));
    }
    vk::submit_and_wait(ctx, [&](VkCommandBuffer cmd) {
        auto barrier = [&](VkImage image, uint32_t levels, VkImageLayout from, VkImageLayout to,
                           VkPipelineStageFlags2 src, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst,
                           VkAccessFlags2 dst_access) {
            VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
            b.srcStageMask = src;
            b.srcAccessMask = src_access;
            b.dstStageMask = dst;
            b.dstAccessMask = dst_access;
            b.oldLayout = from;
            b.newLayout = to;
            b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
            b.image = image;
            b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, 0, 1};
            VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
            dep.imageMemoryBarrierCount = 1;
            dep.pImageMemoryBarriers = &b;
            vkCmdPipelineBarrier2(cmd, &dep);
        };
        VkDeviceSize offset = 0;
        for (const auto& [image, levels] : jobs) {
            const uint32_t n = uint32_t(levels.size());
            barrier(image->image, n, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
            for (uint32_t k = 0; k < n; ++k) {
                VkBufferImageCopy copy{};
                copy.bufferOffset = offset;
                copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, k, 0, 1};
                copy.imageExtent = {uint32_t(levels[k].width), uint32_t(levels[k].height), 1};
                vkCmdCopyBufferToImage(cmd, staging.buffer, image->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                                       &copy);
                offset += levels[k].rgba.size();
            }
            barrier(image->image, n, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
        }
    });
}

} // namespace

namespace {

VkDescriptorPool create_pool(VkDevice device, uint32_t sets) {
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * sets};
    VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pi.maxSets = sets;
    pi.poolSizeCount = 1;
    pi.pPoolSizes = &size;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorPool(device, &pi, nullptr, &pool));
    return pool;
}

VkDescriptorSet allocate_set(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout,
                             VkDescriptorImageInfo base, VkDescriptorImageInfo emissive) {
    VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    ai.descriptorPool = pool;
    ai.descriptorSetCount = 1;
    ai.pSetLayouts = &layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateDescriptorSets(device, &ai, &set));
    VkDescriptorImageInfo infos[2] = {base, emissive};
    VkWriteDescriptorSet w[2]{};
    for (uint32_t i = 0; i < 2; ++i) {
        w[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        w[i].dstSet = set;
        w[i].dstBinding = i == 0 ? gpu::GLINT_BINDING_BASE_TEXTURE : gpu::GLINT_BINDING_EMISSIVE_TEXTURE;
        w[i].descriptorCount = 1;
        w[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w[i].pImageInfo = &infos[i];
    }
    vkUpdateDescriptorSets(device, 2, w, 0, nullptr);
    return set;
}

} // namespace

TextureSet::TextureSet(vk::Context& ctx) : device_(ctx.device) {
    VkDescriptorSetLayoutBinding b[2]{};
    for (uint32_t i = 0; i < 2; ++i) {
        b[i].binding = i == 0 ? gpu::GLINT_BINDING_BASE_TEXTURE : gpu::GLINT_BINDING_EMISSIVE_TEXTURE;
        b[i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        b[i].descriptorCount = 1;
        b[i].stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
    }
    VkDescriptorSetLayoutCreateInfo si{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    si.bindingCount = 2;
    si.pBindings = b;
    VK_CHECK(vkCreateDescriptorSetLayout(device_, &si, nullptr, &layout_));

    const VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    white_ = vk::create_image(ctx, VK_FORMAT_R8G8B8A8_UNORM, {1, 1}, VK_SAMPLE_COUNT_1_BIT, usage,
                              VK_IMAGE_ASPECT_COLOR_BIT);
    std::vector<MipLevel> white{{1, 1, {255, 255, 255, 255}}};
    upload_levels(ctx, {{&white_, white}});
    white_sampler_ = create_sampler(device_, Sampler{});
    white_pool_ = create_pool(device_, 1);
    const VkDescriptorImageInfo w{white_sampler_, white_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    white_set_ = allocate_set(device_, white_pool_, layout_, w, w);
}

TextureSet::~TextureSet() {
    release();
    vkDestroyDescriptorPool(device_, white_pool_, nullptr);
    vkDestroySampler(device_, white_sampler_, nullptr);
    vkDestroyDescriptorSetLayout(device_, layout_, nullptr);
}

void TextureSet::release() {
    if (pool_) vkDestroyDescriptorPool(device_, pool_, nullptr);
    pool_ = VK_NULL_HANDLE;
    material_sets_.clear();
    for (VkSampler s : samplers_) vkDestroySampler(device_, s, nullptr);
    samplers_.clear();
    images_.clear();
}

void TextureSet::upload(vk::Context& ctx, const Scene& scene) {
    release();
    if (scene.textures.empty()) return;
    std::vector<std::pair<const vk::Image*, std::vector<MipLevel>>> jobs;
    images_.reserve(scene.images.size());
    for (const TextureImage& im : scene.images) {
        std::vector<MipLevel> levels = build_mips(im);
        images_.push_back(vk::create_image(ctx, im.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM,
                                           {uint32_t(im.width), uint32_t(im.height)}, VK_SAMPLE_COUNT_1_BIT,
                                           VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                           VK_IMAGE_ASPECT_COLOR_BIT, uint32_t(levels.size())));
        jobs.emplace_back(nullptr, std::move(levels));
    }
    for (size_t i = 0; i < jobs.size(); ++i) jobs[i].first = &images_[i];
    upload_levels(ctx, jobs);
    for (const Texture& t : scene.textures) samplers_.push_back(create_sampler(device_, t.sampler));

    uint32_t textured = 0;
    for (const Material& m : scene.materials) textured += (m.base_color_texture || m.emissive_texture) ? 1 : 0;
    if (textured == 0) return;
    pool_ = create_pool(device_, textured);
    const VkDescriptorImageInfo white{white_sampler_, white_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    auto info = [&](const std::optional<TextureRef>& ref) {
        if (!ref) return white;
        const uint32_t t = ref->texture;
        return VkDescriptorImageInfo{samplers_[t], images_[scene.textures[t].image].view,
                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    };
    material_sets_.assign(scene.materials.size(), white_set_);
    for (size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& m = scene.materials[i];
        if (m.base_color_texture || m.emissive_texture)
            material_sets_[i] =
                allocate_set(device_, pool_, layout_, info(m.base_color_texture), info(m.emissive_texture));
    }
}

} // namespace glint
