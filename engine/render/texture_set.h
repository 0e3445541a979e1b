// A scene's textures on the GPU: one image per Scene::images entry (R8G8B8A8_SRGB for colour
// data, so the sampler decodes before filtering; _UNORM otherwise) with its CPU-made mip levels
// (render/texture_mips.h), one sampler per Scene::textures entry, and one descriptor set
// (GLINT_SET_TEXTURES: base colour, emissive) per material that has a texture. Draws of textured
// scenes are split by material, so a shader indexes no descriptor array: core Vulkan only. A
// white texel stands in for a texture a material does not have, and its set is the one every
// other draw binds.
#pragma once

#include "vk/memory.h"

#include <glint/result.h>
#include <glint/scene.h>

#include <vector>

namespace glint {

class TextureSet {
public:
    explicit TextureSet(vk::Context& ctx);
    ~TextureSet();
    TextureSet(const TextureSet&) = delete;
    TextureSet& operator=(const TextureSet&) = delete;

    VkDescriptorSetLayout layout() const { return layout_; }
    // Uploads the scene's images, makes its samplers and each textured material's set, replacing
    // the previous scene's (the device must be idle).
    void upload(vk::Context& ctx, const Scene& scene);
    // The set a draw of `material` binds (the white one for a material without textures).
    VkDescriptorSet set_for(uint32_t material) const {
        return material < material_sets_.size() ? material_sets_[material] : white_set_;
    }

private:
    void release();
    VkDevice device_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout layout_ = VK_NULL_HANDLE;
    VkDescriptorPool white_pool_ = VK_NULL_HANDLE, pool_ = VK_NULL_HANDLE;
    VkDescriptorSet white_set_ = VK_NULL_HANDLE;
    vk::Image white_;
    VkSampler white_sampler_ = VK_NULL_HANDLE;
    std::vector<vk::Image> images_;
    std::vector<VkSampler> samplers_;
    std::vector<VkDescriptorSet> material_sets_;
};

} // namespace glint
