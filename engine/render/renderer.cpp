// Frame orchestration: scene -> frame data -> buffers -> pipeline (by variant key) -> draw ->
// readback. The one big file of the engine; everything it calls is a thin helper.
#include <glint/renderer.h>
#include <glint/scene_validation.h>

#include "render/frame_data.h"
#include "render/light_tiles.h"
#include "render/resource_budget.h"
#include "render/shadow_pass.h"
#include "render/spec_constants.h"
#include "render/texture_set.h"
#include "render/variant_key.h"
#include "scene/camera.h"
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

#include <algorithm>
#include <chrono>
#include <cstring>
#include <set>
#include <unordered_map>

namespace glint {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// Set 0, as shaders/shade_scene.glsl declares it. The lights are bound twice: all of them as a
// storage buffer (any count), and, when they fit the device's uniform limit, each light set (see
// render/light_tiles.h) in a uniform buffer behind a dynamic offset (fast on llvmpipe).
constexpr int kLightTile = 32; // pixels per side of a light-culling tile
// Exact culling splits the image only when the light evaluations it keeps are at most this share.
constexpr double kMinCullKept = 0.85;
struct BindingSlot {
    uint32_t binding;
    VkDescriptorType type;
};
constexpr uint32_t kBindings = 6;
constexpr BindingSlot kBindingSlots[kBindings] = {
    {gpu::GLINT_BINDING_LIGHTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {gpu::GLINT_BINDING_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {gpu::GLINT_BINDING_LIGHTS_UNIFORM, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC},
    {gpu::GLINT_BINDING_SURFACES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
    {gpu::GLINT_BINDING_SHADOW_MAPS, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
    {gpu::GLINT_BINDING_SHADOW_LAYERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
};

VkFormat color_format(const VariantKey& k) {
    if (k.float_target) return VK_FORMAT_R32G32B32A32_SFLOAT;
    return k.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
}

// Vertex input of each variant: locations as declared in shaders/*.vert.glsl. Binding 1 holds
// the texture coordinates; variants without surface inputs read one zero element (stride 0).
void vertex_layout(Shading shading, bool surface, vk::GraphicsPipelineDesc& d) {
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
    d.bindings.push_back({1, surface ? uint32_t(sizeof(gpu::VertexUv)) : 0u, VK_VERTEX_INPUT_RATE_VERTEX});
    d.attributes.push_back({6, 1, VK_FORMAT_R32G32B32A32_SFLOAT, 0});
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
    uint32_t max_tile = 0; // RendererOptions::max_tile
    std::unique_ptr<vk::PipelineCache> cache;
    VkShaderModule vert[3]{}, frag[3]{}; // indexed by Shading
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    std::unique_ptr<TextureSet> textures;
    std::unique_ptr<ShadowPass> shadows;
    vk::Buffer zero_uv; // the stride-0 texture coordinates of variants without surface inputs
    std::unordered_map<VariantKey, VkPipeline, VariantKeyHash> pipelines;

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
    VariantKey key; // of the last light set (they differ only in light counts and forms)
    gpu::GlintFrame frame{};
    VkClearColorValue background{};
    VkExtent2D image_extent{}; // the whole image; the targets are one tile of it
    TilePlan tiles;
    vk::Buffer flat_vertices, vertices, indices, lights, light_sets, materials, surfaces, uvs, flat_uvs;
    // One draw per shading mode in the scene, and for Phong one per light rectangle when light
    // culling splits the image.
    struct Draw {
        VkRect2D scissor{};
        VkPipeline pipeline = VK_NULL_HANDLE;
        bool flat_stream = false;  // flat objects' polygons (their own vertex stream)
        uint32_t light_offset = 0; // dynamic offset of the rectangle's light set in light_sets
        uint32_t first_index = 0, index_count = 0;
        VkDescriptorSet textures = VK_NULL_HANDLE; // set 1: the draw's material's textures
    };
    std::vector<Draw> draws;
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
        flat_vertices.reset();
        vertices.reset();
        indices.reset();
        lights.reset();
        light_sets.reset();
        materials.reset();
        surfaces.reset();
        uvs.reset();
        flat_uvs.reset();
        zero_uv.reset();
        textures.reset();
        shadows.reset();
        cache.reset();
    }

    void create_layouts() {
        VkDescriptorSetLayoutBinding b[kBindings]{};
        for (uint32_t i = 0; i < kBindings; ++i) {
            b[i].binding = kBindingSlots[i].binding;
            b[i].descriptorType = kBindingSlots[i].type;
            b[i].descriptorCount = 1;
            b[i].stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
        }
        VkDescriptorSetLayoutCreateInfo si{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        si.bindingCount = kBindings;
        si.pBindings = b;
        VK_CHECK(vkCreateDescriptorSetLayout(ctx->device, &si, nullptr, &set_layout));
        VkPushConstantRange pc{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(gpu::GlintFrame)};
        textures = std::make_unique<TextureSet>(*ctx);
        const VkDescriptorSetLayout sets[2] = {set_layout, textures->layout()};
        static_assert(gpu::GLINT_SET_TEXTURES == 1);
        const gpu::VertexUv zero{};
        zero_uv = vk::create_buffer_with(*ctx, &zero, sizeof zero, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        VkPipelineLayoutCreateInfo li{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        li.setLayoutCount = 2;
        li.pSetLayouts = sets;
        li.pushConstantRangeCount = 1;
        li.pPushConstantRanges = &pc;
        VK_CHECK(vkCreatePipelineLayout(ctx->device, &li, nullptr, &layout));
        VkDescriptorPoolSize sizes[3] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4},
                                         {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1},
                                         {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}};
        VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        pi.maxSets = 1;
        pi.poolSizeCount = 3;
        pi.pPoolSizes = sizes;
        VK_CHECK(vkCreateDescriptorPool(ctx->device, &pi, nullptr, &pool));
    }

    VkPipeline pipeline_for(const VariantKey& k, bool* created) {
        *created = false;
        auto it = pipelines.find(k);
        if (it != pipelines.end()) return it->second;
        SpecValues values = spec_values(k);
        VkSpecializationInfo spec = spec_info(values);
        vk::GraphicsPipelineDesc d;
        d.vertex = vert[int(k.shading)];
        d.fragment = frag[int(k.shading)];
        d.specialization = &spec;
        d.layout = layout;
        vertex_layout(k.shading, k.surface, d);
        d.color_format = color_format(k);
        d.depth_format = kDepthFormat;
        d.samples = k.msaa4 ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
        d.cull_back = k.cull_back;
        VkPipeline p = vk::create_graphics_pipeline(*ctx, cache->handle(), d);
        pipelines.emplace(k, p);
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
        targets.depth = vk::create_image(*ctx, kDepthFormat, extent, samples,
                                         VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
        uint32_t bpp = format == VK_FORMAT_R32G32B32A32_SFLOAT ? 16 : 4;
        targets.layout = vk::readback_layout(*ctx, extent.width, extent.height, bpp);
        targets.readback = vk::create_buffer(*ctx, targets.layout.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    }

    Status prepare(const Scene& scene, Target t) {
        auto t0 = Clock::now();
        // The settings as drawn: an orthographic camera lights with the infinite viewer.
        RenderSettings drawn = scene.render;
        drawn.viewer = effective_viewer(scene.camera, drawn.viewer);
        const RenderSettings& r = drawn;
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
        auto tile_plan =
            plan_tiles(scene, *data, t != Target::rgba8, device_memory_limits(ctx->physical, ctx->memory), max_tile);
        if (!tile_plan) return tile_plan.error();
        FrameData& fd = *data;
        // The shadow maps are one array, not tiled: refused up front when it is too big.
        if (shadow_map_bytes(fd.shadows) > double(max_image_bytes))
            return input_error((scene.source.empty() ? std::string("scene") : scene.source.string()) +
                               ": render.shadows: " + std::to_string(fd.shadows.layers.size()) + " shadow maps of " +
                               std::to_string(scene.render.shadows.resolution) + "^2 need " +
                               std::to_string(int(shadow_map_bytes(fd.shadows) / double(1 << 20))) +
                               " MiB, over the 2048 MiB limit: lower render.shadows.resolution (--shadow-resolution), "
                               "the area lights' samples, or share one map per area light (\"area\": \"shared\", "
                               "--area-shadows shared)");

        // The lights each part of the image needs (Phong; render/light_tiles.h). Without culling,
        // or when every tile needs every light, one set and one full-image draw.
        const size_t light_count = fd.lights.size();
        const VkDeviceSize light_size = sizeof(gpu::GlintLight);
        bool lights_in_uniform =
            std::max<VkDeviceSize>(light_count, 1) * light_size <= ctx->info.max_uniform_buffer_range;
        LightTilePlan plan;
        if (fd.draws(Shading::phong) && (r.light_culling || r.light_cutoff > 0) && lights_in_uniform &&
            light_count > 0) {
            LightTileOptions tiles{kLightTile, r.light_cutoff / 255.0, &fd.phong_triangles};
            plan =
                plan_light_tiles(world, fd.punctual, scene.materials, view_projection(scene), r.width, r.height, tiles);
        }
        // Splitting pays in frame time but costs a pipeline (and its JIT) per distinct light set:
        // without a cutoff, split only when it saves a real share of the light evaluations.
        if (!plan.trivial() && r.light_cutoff <= 0 &&
            plan.lights_per_pixel_kept > kMinCullKept * plan.lights_per_pixel_full)
            plan = {};
        const bool split = !plan.trivial();
        // Light set `full_set` holds every light: the unsplit Phong draw and the flat and Gouraud
        // draws (their lights are not culled) read it.
        uint32_t full_set = UINT32_MAX; // none: a split image of Phong objects only
        if (!split) {
            plan.sets.assign(1, {});
            plan.rects.assign(1, LightRect{0, 0, r.width, r.height, 0, {}});
            plan.lights_per_pixel_full = plan.lights_per_pixel_kept = double(light_count);
        }
        if (!split || fd.draws(Shading::flat) || fd.draws(Shading::gouraud)) {
            full_set = uint32_t(split ? plan.sets.size() : 0);
            if (split) plan.sets.emplace_back();
            for (uint32_t i = 0; i < light_count; ++i) plan.sets[full_set].push_back(i);
        }

        // One index buffer: the flat triangles (into the flat vertex stream), then the Gouraud
        // triangles, then the Phong ones, split per light rectangle when culling splits the image
        // (both into the shared vertex stream).
        vkDeviceWaitIdle(ctx->device); // buffers of the previous scene may still be in use
        const VkBufferUsageFlags vb = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
        struct Range {
            Shading shading;
            uint32_t first, count, rect; // rect: index into plan.rects for Phong, else unused
            uint32_t material = 0;       // textured scenes: the one material the range draws
        };
        std::vector<uint32_t> all_indices = fd.flat_indices;
        std::vector<Range> ranges;
        auto append = [&](Shading sh, const uint32_t* idx, size_t n, uint32_t rect) {
            uint32_t first = uint32_t(all_indices.size());
            all_indices.insert(all_indices.end(), idx, idx + n);
            if (n > 0) ranges.push_back({sh, first, uint32_t(n), rect});
        };
        if (!fd.flat_indices.empty()) ranges.push_back({Shading::flat, 0, uint32_t(fd.flat_indices.size()), 0});
        append(Shading::gouraud, fd.gouraud_indices.data(), fd.gouraud_indices.size(), 0);
        if (split) {
            for (uint32_t k = 0; k < plan.rects.size(); ++k) {
                uint32_t first = uint32_t(all_indices.size());
                for (uint32_t tri : plan.rects[k].triangles)
                    all_indices.insert(all_indices.end(), &world.triangles[3 * size_t(tri)],
                                       &world.triangles[3 * size_t(tri)] + 3);
                uint32_t n = uint32_t(all_indices.size()) - first;
                if (n > 0) ranges.push_back({Shading::phong, first, n, k});
            }
        } else {
            append(Shading::phong, fd.phong_indices.data(), fd.phong_indices.size(), 0);
        }
        // A textured scene draws each range's triangles material by material (stable order within
        // a material), so that each draw binds its material's textures (render/texture_set.h).
        if (!scene.textures.empty()) {
            std::vector<Range> by_material;
            std::vector<std::pair<uint32_t, uint32_t>> tris; // (material, first index)
            for (const Range& range : ranges) {
                tris.clear();
                for (uint32_t i = range.first; i < range.first + range.count; i += 3) {
                    const uint32_t v = all_indices[i];
                    tris.push_back(
                        {range.shading == Shading::flat ? fd.flat_vertices[v].material : fd.vertices[v].material, i});
                }
                std::stable_sort(tris.begin(), tris.end(), [](auto a, auto b) { return a.first < b.first; });
                std::vector<uint32_t> sorted;
                sorted.reserve(range.count);
                for (size_t k = 0; k < tris.size(); ++k) {
                    const auto [material, i] = tris[k];
                    if (k == 0 || material != tris[k - 1].first)
                        by_material.push_back(
                            {range.shading, range.first + uint32_t(sorted.size()), 0, range.rect, material});
                    sorted.insert(sorted.end(), all_indices.begin() + i, all_indices.begin() + i + 3);
                    by_material.back().count += 3;
                }
                std::copy(sorted.begin(), sorted.end(), all_indices.begin() + range.first);
            }
            ranges = std::move(by_material);
        }
        flat_vertices.reset();
        vertices.reset();
        if (!fd.flat_vertices.empty())
            flat_vertices = vk::create_buffer_with(*ctx, fd.flat_vertices.data(),
                                                   fd.flat_vertices.size() * sizeof(gpu::FlatVertex), vb);
        if (!fd.vertices.empty())
            vertices = vk::create_buffer_with(*ctx, fd.vertices.data(), fd.vertices.size() * sizeof(gpu::Vertex), vb);
        if (all_indices.empty()) all_indices.push_back(0); // keep a valid buffer for an empty scene
        indices = vk::create_buffer_with(*ctx, all_indices.data(), all_indices.size() * sizeof(uint32_t),
                                         VK_BUFFER_USAGE_INDEX_BUFFER_BIT);

        // Storage binding: every light. Uniform binding: each set's lights at an aligned offset,
        // read through a dynamic offset; its range is the largest set (at least one light, so
        // the shader's one-element array is backed even without lights).
        if (fd.lights.empty()) fd.lights.emplace_back();
        lights = vk::create_buffer_with(*ctx, fd.lights.data(), fd.lights.size() * light_size,
                                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
        VkDeviceSize align = std::max<VkDeviceSize>(ctx->info.min_uniform_buffer_offset_alignment, 16);
        // A split set is padded to a bucket size with copies of its last light whose colours are
        // zero (contribution exactly 0, so the sum and the image are unchanged), so that sets of
        // nearby sizes share one pipeline: fewer pipelines to compile, a few idle evaluations.
        std::vector<std::vector<gpu::GlintLight>> packed_sets;
        std::vector<std::vector<PunctualLight>> punctual_sets;
        for (const auto& light_set : plan.sets) {
            std::vector<gpu::GlintLight> packed;
            std::vector<PunctualLight> subset;
            for (uint32_t i : light_set) {
                packed.push_back(fd.lights[i]);
                subset.push_back(fd.punctual[i]);
            }
            if (split && !packed.empty()) {
                size_t bucket = packed.size() <= 4 ? packed.size() : (packed.size() + 3) / 4 * 4;
                gpu::GlintLight pad = packed.back();
                pad.ambient = pad.diffuse = pad.specular = gpu::vec4(0.0f);
                while (packed.size() < bucket) {
                    packed.push_back(pad);
                    subset.push_back(subset.back());
                }
            }
            packed_sets.push_back(std::move(packed));
            punctual_sets.push_back(std::move(subset));
        }
        VkDeviceSize set_range = light_size;
        for (const auto& set : packed_sets) set_range = std::max<VkDeviceSize>(set_range, set.size() * light_size);
        if (!lights_in_uniform) set_range = light_size;
        VkDeviceSize set_stride = (set_range + align - 1) / align * align;
        std::vector<gpu::GlintLight> set_lights(size_t(set_stride / light_size) * plan.sets.size());
        for (size_t k = 0; k < packed_sets.size() && lights_in_uniform; ++k)
            std::copy(packed_sets[k].begin(), packed_sets[k].end(),
                      set_lights.begin() + k * size_t(set_stride / light_size));
        light_sets = vk::create_buffer_with(*ctx, set_lights.data(), set_lights.size() * light_size,
                                            VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
        materials = vk::create_buffer_with(*ctx, fd.materials.data(), fd.materials.size() * sizeof(gpu::GlintMaterial),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
        surfaces = vk::create_buffer_with(*ctx, fd.surfaces.data(), fd.surfaces.size() * sizeof(gpu::GlintSurface),
                                          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
        uvs.reset();
        flat_uvs.reset();
        if (!fd.uvs.empty())
            uvs = vk::create_buffer_with(*ctx, fd.uvs.data(), fd.uvs.size() * sizeof(gpu::VertexUv), vb);
        if (!fd.flat_uvs.empty())
            flat_uvs = vk::create_buffer_with(*ctx, fd.flat_uvs.data(), fd.flat_uvs.size() * sizeof(gpu::VertexUv), vb);
        textures->upload(*ctx, scene);
        shadows->prepare(fd.shadows, world);

        VK_CHECK(vkResetDescriptorPool(ctx->device, pool, 0));
        VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
        ai.descriptorPool = pool;
        ai.descriptorSetCount = 1;
        ai.pSetLayouts = &set_layout;
        VK_CHECK(vkAllocateDescriptorSets(ctx->device, &ai, &set));
        const VkDescriptorImageInfo shadow_maps = shadows->maps();
        VkDescriptorBufferInfo bi[kBindings] = {{lights.buffer, 0, VK_WHOLE_SIZE},
                                                {materials.buffer, 0, VK_WHOLE_SIZE},
                                                {light_sets.buffer, 0, set_range},
                                                {surfaces.buffer, 0, VK_WHOLE_SIZE},
                                                {},
                                                shadows->layers()};
        VkWriteDescriptorSet w[kBindings]{};
        for (uint32_t i = 0; i < kBindings; ++i) {
            w[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
            w[i].dstSet = set;
            w[i].dstBinding = kBindingSlots[i].binding;
            w[i].descriptorCount = 1;
            w[i].descriptorType = kBindingSlots[i].type;
            if (kBindingSlots[i].type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER)
                w[i].pImageInfo = &shadow_maps;
            else
                w[i].pBufferInfo = &bi[i];
        }
        vkUpdateDescriptorSets(ctx->device, kBindings, w, 0, nullptr);

        // A pipeline per mode and light set's forms (sets with equal counts and forms share one).
        bool created = false;
        std::set<VkPipeline> used;
        std::unordered_map<uint64_t, VkPipeline> by_set; // (set << 2 | shading) -> pipeline
        auto pipeline_of = [&](Shading sh, uint32_t k) {
            auto [it, fresh] = by_set.emplace(uint64_t(k) << 2 | uint64_t(sh), VK_NULL_HANDLE);
            if (!fresh) return it->second;
            SceneForms forms = split && k != full_set
                                   ? light_forms(packed_sets[k], count_kinds(punctual_sets[k]), fd.forms.tinted)
                                   : fd.forms;
            forms.surface = fd.forms.surface;
            forms.cull_back = fd.forms.cull_back;
            forms.all_two_sided = fd.forms.all_two_sided;
            forms.shadow_filter = fd.forms.shadow_filter;
            key = make_variant_key(r, sh, forms, t != Target::rgba8, lights_in_uniform, t == Target::rgba32f_hdr);
            bool c = false;
            it->second = pipeline_for(key, &c);
            created = created || c;
            used.insert(it->second);
            return it->second;
        };
        draws.clear();
        for (const Range& range : ranges) {
            Draw d;
            const bool phong_rect = range.shading == Shading::phong && split;
            const LightRect& rect = plan.rects[phong_rect ? range.rect : 0];
            const uint32_t k = phong_rect ? rect.set : full_set;
            d.scissor = phong_rect ? VkRect2D{{rect.x, rect.y}, {uint32_t(rect.width), uint32_t(rect.height)}}
                                   : VkRect2D{{0, 0}, {uint32_t(r.width), uint32_t(r.height)}};
            d.pipeline = pipeline_of(range.shading, k);
            d.flat_stream = range.shading == Shading::flat;
            d.light_offset = uint32_t(k * set_stride);
            d.first_index = range.first;
            d.index_count = range.count;
            d.textures = textures->set_for(scene.textures.empty() ? UINT32_MAX : range.material);
            draws.push_back(d);
        }
        if (draws.empty())
            key = make_variant_key(r, r.shading, fd.forms, t != Target::rgba8, lights_in_uniform,
                                   t == Target::rgba32f_hdr);
        tiles = *tile_plan;
        image_extent = {uint32_t(r.width), uint32_t(r.height)};
        ensure_targets({std::min(image_extent.width, tiles.tile), std::min(image_extent.height, tiles.tile)},
                       color_format(key), key.msaa4);

        frame = fd.frame;
        // The shaders write alpha 1, so a transparent clear leaves alpha 0 where nothing was drawn
        // (fractions at MSAA edges, with colour premultiplied by them).
        background =
            r.transparent_background
                ? VkClearColorValue{{0.0f, 0.0f, 0.0f, 0.0f}}
                : VkClearColorValue{{float(r.background.x), float(r.background.y), float(r.background.z), 1.0f}};
        target = t;
        prepared = true;
        stats = {};
        stats.prepare_ms = ms_since(t0);
        stats.triangles = fd.triangle_count;
        stats.lights = fd.forms.counts.total();
        stats.pipeline_created = created;
        stats.light_rects = uint32_t(plan.rects.size());
        stats.tiles = tiles.count();
        stats.pipelines_used = uint32_t(used.size());
        stats.lights_per_pixel = plan.lights_per_pixel_kept;
        stats.shadow_layers = uint32_t(fd.shadows.layers.size());
        return Ok{};
    }

    // Records the pass that draws the tile whose top-left pixel is `origin` in the image. The
    // viewport is the whole image's, moved by -origin, so every vertex lands at its untiled window
    // position minus a whole number of pixels: coverage is the untiled frame's; interpolated values
    // may round differently by an ulp (lavapipe sets up attribute planes relative to the
    // framebuffer's origin), which moves a few values per 10^5 by 1/255.
    void record(VkCommandBuffer cmd, VkOffset2D origin) {
        const VkImageLayout color_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        const VkPipelineStageFlags2 color_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
        const VkAccessFlags2 color_access =
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
        image_barrier(cmd, targets.color.image, VK_IMAGE_ASPECT_COLOR_BIT, color_layout, color_stage, color_access);
        if (targets.msaa4)
            image_barrier(cmd, targets.msaa_color.image, VK_IMAGE_ASPECT_COLOR_BIT, color_layout, color_stage,
                          color_access);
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

        VkViewport vp{
            -float(origin.x), -float(origin.y), float(image_extent.width), float(image_extent.height), 0.0f, 1.0f};
        vkCmdSetViewport(cmd, 0, 1, &vp);
        if (!draws.empty()) {
            vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof(gpu::GlintFrame), &frame);
            vkCmdBindIndexBuffer(cmd, indices.buffer, 0, VK_INDEX_TYPE_UINT32);
        }
        VkPipeline bound = VK_NULL_HANDLE;
        VkBuffer bound_vertices = VK_NULL_HANDLE;
        VkDescriptorSet bound_textures = VK_NULL_HANDLE;
        for (const Draw& d : draws) {
            if (d.pipeline != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = d.pipeline);
            VkBuffer vb = d.flat_stream ? flat_vertices.buffer : vertices.buffer;
            if (vb != bound_vertices) {
                const vk::Buffer& uv = d.flat_stream ? flat_uvs : uvs;
                VkBuffer streams[2] = {vb, uv.buffer ? uv.buffer : zero_uv.buffer};
                VkDeviceSize offsets[2] = {0, 0};
                vkCmdBindVertexBuffers(cmd, 0, 2, streams, offsets);
                bound_vertices = vb;
            }
            // The draw's scissor (image coordinates) within this tile, in the tile's coordinates.
            const int32_t x0 = std::max(d.scissor.offset.x, origin.x), y0 = std::max(d.scissor.offset.y, origin.y);
            const int32_t x1 = std::min<int32_t>(d.scissor.offset.x + int32_t(d.scissor.extent.width),
                                                 origin.x + int32_t(targets.extent.width));
            const int32_t y1 = std::min<int32_t>(d.scissor.offset.y + int32_t(d.scissor.extent.height),
                                                 origin.y + int32_t(targets.extent.height));
            if (x1 <= x0 || y1 <= y0) continue;
            const VkRect2D scissor{{x0 - origin.x, y0 - origin.y}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 1, &d.light_offset);
            if (d.textures != bound_textures)
                vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, gpu::GLINT_SET_TEXTURES, 1,
                                        &(bound_textures = d.textures), 0, nullptr);
            vkCmdSetScissor(cmd, 0, 1, &scissor);
            vkCmdDrawIndexed(cmd, d.index_count, 1, d.first_index, 0, 0);
        }
        vkCmdEndRendering(cmd);
        vk::record_readback(cmd, targets.color, targets.readback, targets.layout);
    }

    Status draw(void* out, Target want) {
        if (!prepared) return runtime_error("draw() called before prepare()");
        if ((want == Target::rgba8) != (target == Target::rgba8))
            return runtime_error("draw(): the image type does not match the prepared target");
        auto t0 = Clock::now();
        // The shadow maps once per frame, before the tiles that read them.
        const bool shadow_first = shadows->active() && tiles.count() > 1;
        if (shadow_first) vk::submit_and_wait(*ctx, [&](VkCommandBuffer cmd) { shadows->record(cmd); });
        if (tiles.count() == 1) {
            vk::submit_and_wait(*ctx, [&](VkCommandBuffer cmd) {
                shadows->record(cmd);
                record(cmd, {0, 0});
            });
            vk::read_rows(*ctx, targets.readback, targets.layout, out);
        } else {
            const size_t bpp = targets.layout.bytes_per_pixel, pitch = size_t(image_extent.width) * bpp;
            for (uint32_t ty = 0; ty < tiles.rows; ++ty)
                for (uint32_t tx = 0; tx < tiles.columns; ++tx) {
                    const VkOffset2D origin{int32_t(tx * tiles.tile), int32_t(ty * tiles.tile)};
                    vk::submit_and_wait(*ctx, [&](VkCommandBuffer cmd) { record(cmd, origin); });
                    vk::read_rect(*ctx, targets.readback, targets.layout, image_extent.width - uint32_t(origin.x),
                                  image_extent.height - uint32_t(origin.y),
                                  static_cast<uint8_t*>(out) + size_t(origin.y) * pitch + size_t(origin.x) * bpp,
                                  pitch);
                }
        }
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
    impl->max_tile = options.max_tile;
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
    impl->shadows = std::make_unique<ShadowPass>(*impl->ctx, impl->cache->handle());
    return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

Status Renderer::prepare(const Scene& scene, Target target) {
    // A scene built in code is held to the loader's rules (a bad material index would render black).
    if (Status s = validate_scene(scene); !s) return s;
    try {
        if (scene.materials.empty()) { // as a loaded scene without materials: the default one
            Scene with_default = scene;
            with_default.materials.push_back(default_material());
            return impl_->prepare(with_default, target);
        }
        return impl_->prepare(scene, target);
    } catch (const vk::AllocationError& e) {
        // resource_budget.h refuses what is known to be too big; this is the rest
        return runtime_error(e.message, ErrorDomain::vulkan);
    }
}

Result<Image8> Renderer::draw8() {
    Image8 img(int(impl_->image_extent.width), int(impl_->image_extent.height));
    Status s = impl_->draw(img.rgba.data(), Target::rgba8);
    if (!s) return s.error();
    return img;
}

Result<ImageF> Renderer::draw_float() {
    ImageF img(int(impl_->image_extent.width), int(impl_->image_extent.height));
    // Either float target (the same layout); an 8-bit one is refused by draw().
    Status s = impl_->draw(img.rgba.data(), impl_->target == Target::rgba8 ? Target::rgba32f : impl_->target);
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

Result<ImageF> Renderer::render_hdr(const Scene& scene) {
    Status s = prepare(scene, Target::rgba32f_hdr);
    if (!s) return s.error();
    return draw_float();
}

const FrameStats& Renderer::stats() const { return impl_->stats; }
StartupStats Renderer::startup() const {
    return {impl_->ctx->instance_ms, impl_->ctx->enumerate_ms, impl_->ctx->device_ms};
}
const DeviceInfo& Renderer::device() const { return impl_->ctx->info; }
uint32_t Renderer::validation_messages() const { return impl_->ctx->validation_messages.load(); }
size_t Renderer::pipeline_count() const { return impl_->pipelines.size(); }

} // namespace glint
