// Shader modules, pipelines and the on-disk VkPipelineCache.
#pragma once

#include "vk/context.h"

#include <vulkan/vulkan.h>

#include <filesystem>
#include <vector>

namespace glint::vk {

VkShaderModule create_shader_module(const Context& ctx, const uint32_t* code, size_t size_bytes);

struct GraphicsPipelineDesc {
    VkShaderModule vertex = VK_NULL_HANDLE;
    VkShaderModule fragment = VK_NULL_HANDLE;             // null: depth only (no fragment stage, no colour)
    const VkSpecializationInfo* specialization = nullptr; // both stages
    VkPipelineLayout layout = VK_NULL_HANDLE;
    std::vector<VkVertexInputBindingDescription> bindings;
    std::vector<VkVertexInputAttributeDescription> attributes;
    VkFormat color_format = VK_FORMAT_R8G8B8A8_UNORM; // ignored without a fragment stage
    VkFormat depth_format = VK_FORMAT_D32_SFLOAT;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    bool cull_back = false; // glTF single-sided materials; otherwise nothing is culled
};

// Dynamic rendering, triangle lists, no culling unless cull_back (back faces are drawn, lit per two_sided),
// depth test LESS, dynamic viewport and scissor.
VkPipeline create_graphics_pipeline(const Context& ctx, VkPipelineCache cache, const GraphicsPipelineDesc& desc);
VkPipeline create_compute_pipeline(const Context& ctx, VkPipelineCache cache, VkShaderModule module,
                                   VkPipelineLayout layout, const VkSpecializationInfo* spec = nullptr);

// A VkPipelineCache persisted under `dir`, in a file named after everything that decides whether
// the data is valid: vendor, device, driver version and pipelineCacheUUID. On drivers whose cache
// holds nothing (lavapipe: a 32-byte header, the same UUID for every Mesa version; Mesa keeps its
// own shader disk cache instead) it is neither read nor written.
class PipelineCache {
public:
    PipelineCache(const Context& ctx, bool persist, std::filesystem::path dir);
    ~PipelineCache();
    PipelineCache(const PipelineCache&) = delete;
    PipelineCache& operator=(const PipelineCache&) = delete;
    VkPipelineCache handle() const { return cache_; }

private:
    const Context& ctx_;
    VkPipelineCache cache_ = VK_NULL_HANDLE;
    bool persist_ = false;
    std::filesystem::path file_;
};

// $GLINT_CACHE_DIR, else $XDG_CACHE_HOME/glint, else ~/.cache/glint.
std::filesystem::path default_cache_dir();

} // namespace glint::vk
