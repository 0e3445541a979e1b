// The shadow pass: the depth array a ShadowPlan describes (model/shadow_maps.h), drawn before the
// frame, one depth-only pass per layer, and bound for the shading pipelines to read (set 0,
// GLINT_BINDING_SHADOW_MAPS and _LAYERS). Without shadows it binds a 1x1 array and its one layer
// entry, and records nothing.
#pragma once

#include "model/shadow_maps.h"
#include "scene/world.h"
#include "vk/context.h"
#include "vk/memory.h"

#include <vulkan/vulkan.h>

#include <vector>

namespace glint {

class ShadowPass {
public:
    ShadowPass(vk::Context& ctx, VkPipelineCache cache);
    ~ShadowPass();
    ShadowPass(const ShadowPass&) = delete;
    ShadowPass& operator=(const ShadowPass&) = delete;

    // Uploads the world's triangles (every one casts) and the plan's layers, and makes the depth
    // array (remade only when its size or layer count change). Throws vk::AllocationError.
    void prepare(const ShadowPlan& plan, const WorldMesh& world);
    // Draws every layer and leaves the array readable by the vertex and fragment stages.
    void record(VkCommandBuffer cmd);
    bool active() const { return layer_count_ > 0; }

    VkDescriptorImageInfo maps() const;
    VkDescriptorBufferInfo layers() const;

private:
    vk::Context& ctx_;
    VkPipelineCache cache_;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkShaderModule vertex_ = VK_NULL_HANDLE;
    VkSampler sampler_ = VK_NULL_HANDLE;
    vk::Image dummy_; // 1x1, one layer, depth 1 (no shadows)
    vk::Image array_;
    std::vector<VkImageView> layer_views_;
    std::vector<glm::mat4> view_proj_;
    vk::Buffer positions_, indices_, layer_data_, dummy_layer_;
    uint32_t index_count_ = 0, layer_count_ = 0, resolution_ = 0;
    void destroy_views();
};

} // namespace glint
