// Frame orchestration: scene -> frame data -> buffers -> pipeline (by variant key) -> draw ->
// readback. The one big file of the engine; everything it calls is a thin helper.
#include <glint/renderer.h>

#include "render/frame_data.h"
#include "render/resource_budget.h"
#include "render/variant_key.h"
#include "scene/world.h"
#include "vk/check.h"
#include "vk/context.h"
#include "vk/memory.h"
#include "vk/pipeline.h"
#include "vk/readback.h"

#include <glint_spirv/flat_frag.h>
#include <glint_spirv/flat_vert.h>
#include <glint_spirv/gouraud_frag.h>
#include <glint_spirv/gouraud_vert.h>
#include <glint_spirv/phong_frag.h>
#include <glint_spirv/phong_vert.h>

#include <chrono>
#include <cstring>
#include <unordered_map>

namespace glint {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

VkFormat color_format(const VariantKey& k) {
    if (k.float_target) return VK_FORMAT_R32G32B32A32_SFLOAT;
    return k.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
}

// Vertex input of each variant: locations as declared in shaders/*.vert.glsl.
void vertex_layout(Shading shading, vk::GraphicsPipelineDesc& d) {
    using gpu::FlatVertex;
    using gpu::Vertex;
    if (shading == Shading::flat) {
        d.bindings = {{0, sizeof(FlatVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
        d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(FlatVertex, position)},
                        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(FlatVertex, normal)},
                        {2, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(FlatVertex, tint)},
                        {3, 0, VK_FORMAT_R32_UINT, offsetof(FlatVertex, material)},
                        {4, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(FlatVertex, light_point)},
                        {5, 0, VK_FORMAT_R32_UINT, offsetof(FlatVertex, lit)}};
    } else {
        d.bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
        d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
                        {2, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, tint)},
                        {3, 0, VK_FORMAT_R32_UINT, offsetof(Vertex, material)}};
    }
}

void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout new_layout,
                   VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    b.srcAccessMask = 0;
    b.dstStageMask = dst_stage;
    b.dstAccessMask = dst_access;
    b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED; // contents are cleared every frame
    b.newLayout = new_layout;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, 0, 1, 0, 1};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

} // namespace

struct Renderer::Impl {
    std::unique_ptr<vk::Context> ctx;
    std::unique_ptr<vk::PipelineCache> cache;
    VkShaderModule vert[3]{}, frag[3]{}; // indexed by Shading
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    std::unordered_map<uint64_t, VkPipeline> pipelines;

    // Render targets, rebuilt when size, format or sample count change.
    struct Targets {
        VkExtent2D extent{};
        VkFormat format = VK_FORMAT_UNDEFINED;
        bool msaa4 = false;
        vk::Image color, msaa_color, depth;
        vk::Buffer readback;
        vk::ReadbackLayout layout;
    } targets;

    // The prepared scene.
    bool prepared = false;
    Target target = Target::rgba8;
    VariantKey key;
    VkPipeline pipeline = VK_NULL_HANDLE;
    gpu::GlintFrame frame{};
    VkClearColorValue background{};
    vk::Buffer vertices, indices, lights, materials;
    uint32_t draw_count = 0;
    bool indexed = true;
    FrameStats stats;

    ~Impl() {
        if (!ctx) return;
        VkDevice d = ctx->device;
        vkDeviceWaitIdle(d);
        for (auto& [k, p] : pipelines) vkDestroyPipeline(d, p, nullptr);
        for (int i = 0; i < 3; ++i) {
            vkDestroyShaderModule(d, vert[i], nullptr);
            vkDestroyShaderModule(d, frag[i], nullptr);
        }
        vkDestroyDescriptorPool(d, pool, nullptr);
        vkDestroyPipelineLayout(d, layout, nullptr);
        vkDestroyDescriptorSetLayout(d, set_layout, nullptr);
        targets = {};
        vertices.reset();
        indices.reset();
        lights.reset();
        materials.reset();
        cache.reset();
    }

    void create_layouts() {
        VkDescriptorSetLayoutBinding b[2]{};
        for (uint32_t i = 0; i < 2; ++i) {
            b[i].binding = i == 0 ? gpu::GLINT_BINDING_LIGHTS : gpu::GLINT_BINDING_MATERIALS;
            b[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            b[i].descriptorCount = 1;
            b[i].stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
        }
        VkDescriptorSetLayoutCreateInfo si{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        si.bindingCount = 2;
        si.pBindings = b;
        VK_CHECK(vkCreateDescriptorSetLayout(ctx->device, &si, nullptr, &set_layout));
        VkPushConstantRange pc{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::GlintFrame)};
        VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        li.setLayoutCount = 1;
        li.pSetLayouts = &set_layout;
        li.pushConstantRangeCount = 1;
        li.pPushConstantRanges = &pc;
        VK_CHECK(vkCreatePipelineLayout(ctx->device, &li, nullptr, &layout));
        VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2};
        VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        pi.maxSets = 1;
        pi.poolSizeCount = 1;
        pi.pPoolSizes = &size;
        VK_CHECK(vkCreateDescriptorPool(ctx->device, &pi, nullptr, &pool));
    }

    VkPipeline pipeline_for(const VariantKey& k, bool* created) {
        *created = false;
        auto it = pipelines.find(k.bits());
        if (it != pipelines.end()) return it->second;
        vk::SpecConstants spec({k.counts.directional, k.counts.point, k.counts.spot, uint32_t(k.blinn),
                                uint32_t(k.infinite_viewer), uint32_t(k.two_sided), uint32_t(k.specular),
                                uint32_t(k.clamp_vertex)});
        vk::GraphicsPipelineDesc d;
        d.vertex = vert[int(k.shading)];
        d.fragment = frag[int(k.shading)];
        d.specialization = spec.info();
        d.layout = layout;
        vertex_layout(k.shading, d);
        d.color_format = color_format(k);
        d.depth_format = kDepthFormat;
        d.samples = k.msaa4 ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
        VkPipeline p = vk::create_graphics_pipeline(*ctx, cache->handle(), d);
        pipelines.emplace(k.bits(), p);
        *created = true;
        return p;
    }

    void ensure_targets(VkExtent2D extent, VkFormat format, bool msaa4) {
        if (targets.color.image && targets.extent.width == extent.width && targets.extent.height == extent.height &&
            targets.format == format && targets.msaa4 == msaa4)
            return;
        vkDeviceWaitIdle(ctx->device);
        targets = {};
        targets.extent = extent;
        targets.format = format;
        targets.msaa4 = msaa4;
        targets.color = vk::create_image(*ctx, format, extent, VK_SAMPLE_COUNT_1_BIT,
                                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                         VK_IMAGE_ASPECT_COLOR_BIT);
        VkSampleCountFlagBits samples = msaa4 ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
        if (msaa4)
            targets.msaa_color = vk::create_image(*ctx, format, extent, samples, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                                  VK_IMAGE_ASPECT_COLOR_BIT);
        targets.depth = vk::create_image(*ctx, kDepthFormat, extent, samples, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                         VK_IMAGE_ASPECT_DEPTH_BIT);
        uint32_t bpp = format == VK_FORMAT_R32G32B32A32_SFLOAT ? 16 : 4;
        targets.layout = vk::readback_layout(*ctx, extent.width, extent.height, bpp);
        targets.readback = vk::create_buffer(*ctx, targets.layout.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    }

    Status prepare(const Scene& scene, Target t) {
        auto t0 = Clock::now();
        const RenderSettings& r = scene.render;
        if (r.width < 1 || r.height < 1 || uint32_t(r.width) > ctx->info.max_image_dimension_2d ||
            uint32_t(r.height) > ctx->info.max_image_dimension_2d)
            return input_error("image size " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                               " is outside what " + ctx->info.name + " can render (1 to " +
                               std::to_string(ctx->info.max_image_dimension_2d) + " per side)");
        if (r.msaa != 1 && r.msaa != 4) return input_error("msaa must be 1 or 4, got " + std::to_string(r.msaa));
        if (r.msaa == 4 && !(ctx->info.max_color_samples & VK_SAMPLE_COUNT_4_BIT))
            return input_error("msaa 4 is not supported by " + ctx->info.name);

        WorldMesh world = build_world(scene);
        auto data = build_frame_data(scene, world);
        if (!data) return data.error();
        if (Status s = check_frame_budget(scene, estimate_frame(scene, *data, t == Target::rgba32f),
                                          device_memory_limits(ctx->physical, ctx->memory)); !s)
            return s;

        vkDeviceWaitIdle(ctx->device); // buffers of the previous scene may still be in use
        VkBufferUsageFlags vb = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
        if (r.shading == Shading::flat) {
            vertices = vk::create_buffer_with(*ctx, data->flat_vertices.data(),
                                              data->flat_vertices.size() * sizeof(gpu::FlatVertex), vb);
            indices = vk::create_buffer_with(*ctx, data->flat_indices.data(), data->flat_indices.size() * sizeof(uint32_t),
                                             VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
            draw_count = uint32_t(data->flat_indices.size());
            indexed = true;
        } else {
            vertices = vk::create_buffer_with(*ctx, data->vertices.data(), data->vertices.size() * sizeof(gpu::Vertex), vb);
            indices = vk::create_buffer_with(*ctx, data->indices.data(), data->indices.size() * sizeof(uint32_t),
                                             VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
            draw_count = uint32_t(data->indices.size());
            indexed = true;
        }
        lights = vk::create_buffer_with(*ctx, data->lights.data(), data->lights.size() * sizeof(gpu::GlintLight),
                                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
        materials = vk::create_buffer_with(*ctx, data->materials.data(),
                                           data->materials.size() * sizeof(gpu::GlintMaterial),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

        VK_CHECK(vkResetDescriptorPool(ctx->device, pool, 0));
        VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        ai.descriptorPool = pool;
        ai.descriptorSetCount = 1;
        ai.pSetLayouts = &set_layout;
        VK_CHECK(vkAllocateDescriptorSets(ctx->device, &ai, &set));
        VkDescriptorBufferInfo bi[2] = {{lights.buffer, 0, VK_WHOLE_SIZE}, {materials.buffer, 0, VK_WHOLE_SIZE}};
        VkWriteDescriptorSet w[2]{};
        for (uint32_t i = 0; i < 2; ++i) {
            w[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
            w[i].dstSet = set;
            w[i].dstBinding = i == 0 ? gpu::GLINT_BINDING_LIGHTS : gpu::GLINT_BINDING_MATERIALS;
            w[i].descriptorCount = 1;
            w[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            w[i].pBufferInfo = &bi[i];
        }
        vkUpdateDescriptorSets(ctx->device, 2, w, 0, nullptr);

        key = make_variant_key(r, data->counts, t == Target::rgba32f);
        bool created = false;
        pipeline = pipeline_for(key, &created);
        ensure_targets({uint32_t(r.width), uint32_t(r.height)}, color_format(key), key.msaa4);

        frame = data->frame;
        background = {{float(r.background.x), float(r.background.y), float(r.background.z), 1.0f}};
        target = t;
        prepared = true;
        stats = {};
        stats.prepare_ms = ms_since(t0);
        stats.triangles = data->triangle_count;
        stats.lights = data->counts.total();
        stats.pipeline_created = created;
        return Ok{};
    }

    void record(VkCommandBuffer cmd) {
        const VkImageLayout color_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        const VkPipelineStageFlags2 color_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
        const VkAccessFlags2 color_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
        image_barrier(cmd, targets.color.image, VK_IMAGE_ASPECT_COLOR_BIT, color_layout, color_stage, color_access);
        if (targets.msaa4)
            image_barrier(cmd, targets.msaa_color.image, VK_IMAGE_ASPECT_COLOR_BIT, color_layout, color_stage, color_access);
        image_barrier(cmd, targets.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);

        VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        color.imageLayout = color_layout;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        color.clearValue.color = background;
        if (targets.msaa4) {
            color.imageView = targets.msaa_color.view;
            color.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
            color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
            color.resolveImageView = targets.color.view;
            color.resolveImageLayout = color_layout;
        } else {
            color.imageView = targets.color.view;
            color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        }
        VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depth.imageView = targets.depth.view;
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        depth.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
        ri.renderArea = {{0, 0}, targets.extent};
        ri.layerCount = 1;
        ri.colorAttachmentCount = 1;
        ri.pColorAttachments = &color;
        ri.pDepthAttachment = &depth;
        vkCmdBeginRendering(cmd, &ri);

        VkViewport vp{0, 0, float(targets.extent.width), float(targets.extent.height), 0.0f, 1.0f};
        VkRect2D scissor{{0, 0}, targets.extent};
        vkCmdSetViewport(cmd, 0, 1, &vp);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        if (draw_count > 0) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
            vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof(gpu::GlintFrame), &frame);
            VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(cmd, 0, 1, &vertices.buffer, &offset);
            if (indexed) {
                vkCmdBindIndexBuffer(cmd, indices.buffer, 0, VK_INDEX_TYPE_UINT32);
                vkCmdDrawIndexed(cmd, draw_count, 1, 0, 0, 0);
            } else {
                vkCmdDraw(cmd, draw_count, 1, 0, 0);
            }
        }
        vkCmdEndRendering(cmd);
        vk::record_readback(cmd, targets.color, targets.readback, targets.layout);
    }

    Status draw(void* out, Target want) {
        if (!prepared) return runtime_error("draw() called before prepare()");
        if (want != target) return runtime_error("draw(): the image type does not match the prepared target");
        auto t0 = Clock::now();
        vk::submit_and_wait(*ctx, [&](VkCommandBuffer cmd) { record(cmd); });
        vk::read_rows(*ctx, targets.readback, targets.layout, out);
        stats.draw_ms = ms_since(t0);
        return Ok{};
    }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create(const RendererOptions& options) {
    auto ctx = vk::create_context(options.device);
    if (!ctx) return ctx.error();
    auto impl = std::make_unique<Impl>();
    impl->ctx = std::move(ctx.value());
    impl->cache = std::make_unique<vk::PipelineCache>(
        *impl->ctx, options.pipeline_cache, options.cache_dir.empty() ? vk::default_cache_dir() : options.cache_dir);
    const vk::Context& c = *impl->ctx;
    impl->vert[int(Shading::flat)] = vk::create_shader_module(c, flat_vert_spv, flat_vert_spv_size);
    impl->frag[int(Shading::flat)] = vk::create_shader_module(c, flat_frag_spv, flat_frag_spv_size);
    impl->vert[int(Shading::gouraud)] = vk::create_shader_module(c, gouraud_vert_spv, gouraud_vert_spv_size);
    impl->frag[int(Shading::gouraud)] = vk::create_shader_module(c, gouraud_frag_spv, gouraud_frag_spv_size);
    impl->vert[int(Shading::phong)] = vk::create_shader_module(c, phong_vert_spv, phong_vert_spv_size);
    impl->frag[int(Shading::phong)] = vk::create_shader_module(c, phong_frag_spv, phong_frag_spv_size);
    impl->create_layouts();
    return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

Status Renderer::prepare(const Scene& scene, Target target) {
    try {
        return impl_->prepare(scene, target);
    } catch (const vk::AllocationError& e) {
        return runtime_error(e.message); // resource_budget.h refuses what is known to be too big; this is the rest
    }
}

Result<Image8> Renderer::draw8() {
    Image8 img(int(impl_->targets.extent.width), int(impl_->targets.extent.height));
    Status s = impl_->draw(img.rgba.data(), Target::rgba8);
    if (!s) return s.error();
    return img;
}

Result<ImageF> Renderer::draw_float() {
    ImageF img(int(impl_->targets.extent.width), int(impl_->targets.extent.height));
    Status s = impl_->draw(img.rgba.data(), Target::rgba32f);
    if (!s) return s.error();
    return img;
}

Result<Image8> Renderer::render(const Scene& scene) {
    Status s = prepare(scene, Target::rgba8);
    if (!s) return s.error();
    return draw8();
}

Result<ImageF> Renderer::render_float(const Scene& scene) {
    Status s = prepare(scene, Target::rgba32f);
    if (!s) return s.error();
    return draw_float();
}

const FrameStats& Renderer::stats() const { return impl_->stats; }
const DeviceInfo& Renderer::device() const { return impl_->ctx->info; }
uint32_t Renderer::validation_messages() const { return impl_->ctx->validation_messages.load(); }
size_t Renderer::pipeline_count() const { return impl_->pipelines.size(); }

} // namespace glint
