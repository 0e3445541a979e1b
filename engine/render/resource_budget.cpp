#include "render/resource_budget.h"

#include <algorithm>
#include <utility>
#include <cstdio>

namespace glint {

FrameFootprint estimate_frame(const Scene& scene, const FrameData& data, bool float_target, uint32_t tile) {
    const RenderSettings& r = scene.render;
    const uint64_t w = uint64_t(std::max(r.width, 0)), h = uint64_t(std::max(r.height, 0));
    const uint64_t pixels = w * h;
    const uint64_t target_pixels = tile ? std::min<uint64_t>(w, tile) * std::min<uint64_t>(h, tile) : pixels;
    const uint64_t samples = r.msaa == 4 ? 4 : 1;
    const uint64_t bpp = float_target ? 16 : 4;
    FrameFootprint f;
    f.color = target_pixels * bpp;
    f.msaa_color = samples > 1 ? target_pixels * bpp * samples : 0;
    f.depth = target_pixels * 4 * samples;
    f.readback = target_pixels * bpp;
    f.image = pixels * bpp;
    const uint64_t vertex_bytes =
        data.vertices.size() * sizeof(gpu::Vertex) + data.flat_vertices.size() * sizeof(gpu::FlatVertex);
    const uint64_t index_bytes =
        (data.flat_indices.size() + data.gouraud_indices.size() + data.phong_indices.size()) * sizeof(uint32_t);
    f.meshes = vertex_bytes + index_bytes;
    f.largest_buffer = std::max(vertex_bytes, index_bytes);
    f.other = data.lights.size() * sizeof(gpu::GlintLight) + data.materials.size() * sizeof(gpu::GlintMaterial) +
              data.surfaces.size() * sizeof(gpu::GlintSurface) +
              (data.uvs.size() + data.flat_uvs.size()) * sizeof(gpu::VertexUv);
    for (const TextureImage& im : scene.images) {
        const uint64_t level0 = uint64_t(std::max(im.width, 0)) * uint64_t(std::max(im.height, 0)) * 4;
        const uint64_t with_mips = level0 + level0 / 3 + 4 * 64; // the chain's sum, with rounding room
        f.textures += with_mips;
        f.largest_texture = std::max(f.largest_texture, with_mips);
    }
    const uint64_t lights = std::max<uint64_t>(data.forms.counts.total(), 1);
    // Per mode present: Phong at most every sample, Gouraud every vertex, flat one per triangle.
    bool uses[3] = {false, false, false};
    uses[int(r.shading)] = scene.objects.empty();
    for (const Object& o : scene.objects) uses[int(shading_of(scene, o))] = true;
    uint64_t points = 0;
    if (uses[int(Shading::phong)]) points += pixels * samples;
    if (uses[int(Shading::gouraud)]) points += data.vertices.size();
    if (uses[int(Shading::flat)]) points += data.flat_indices.size() / 3;
    f.light_evaluations = points * lights;
    return f;
}

uint64_t DeviceMemoryLimits::single_allocation() const {
    if (largest_heap && max_allocation) return std::min(largest_heap, max_allocation);
    return largest_heap ? largest_heap : max_allocation;
}

DeviceMemoryLimits device_memory_limits(VkPhysicalDevice physical, const VkPhysicalDeviceMemoryProperties& memory) {
    DeviceMemoryLimits limits;
    for (uint32_t i = 0; i < memory.memoryHeapCount && i < VK_MAX_MEMORY_HEAPS; ++i)
        if (memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
            limits.largest_heap = std::max<uint64_t>(limits.largest_heap, memory.memoryHeaps[i].size);
    if (physical) {
        VkPhysicalDeviceMaintenance3Properties m3{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
        VkPhysicalDeviceProperties2 p{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
        p.pNext = &m3;
        vkGetPhysicalDeviceProperties2(physical, &p);
        limits.max_allocation = m3.maxMemoryAllocationSize;
    }
    return limits;
}

std::string format_bytes(uint64_t bytes) {
    char buf[32];
    if (bytes >= (uint64_t(1) << 30))
        std::snprintf(buf, sizeof buf, "%.1f GiB", double(bytes) / double(uint64_t(1) << 30));
    else if (bytes >= (uint64_t(1) << 20))
        std::snprintf(buf, sizeof buf, "%.0f MiB", double(bytes) / double(1 << 20));
    else
        std::snprintf(buf, sizeof buf, "%.0f KiB", double(bytes) / 1024.0);
    return buf;
}

Status check_frame_budget(const Scene& scene, const FrameFootprint& f, const DeviceMemoryLimits& device) {
    const RenderSettings& r = scene.render;
    const std::string source = scene.source.empty() ? std::string("the scene") : scene.source.string();
    const std::string size =
        std::to_string(r.width) + "x" + std::to_string(r.height) + (r.msaa == 4 ? " with msaa 4" : "");
    if (const uint64_t single = device.single_allocation(); single > 0) {
        const std::pair<uint64_t, const char*> parts[] = {{f.msaa_color, "multisampled colour target"},
                                                          {f.color, "colour target"},
                                                          {f.depth, "depth target"},
                                                          {f.readback, "readback buffer"},
                                                          {f.largest_buffer, "mesh buffer"},
                                                          {f.largest_texture, "texture"}};
        for (const auto& [bytes, what] : parts) {
            if (bytes <= single) continue;
            return input_error(source + ": the frame is too large: rendering " + size + " needs a " +
                               format_bytes(bytes) + " " + what + ", more than the " + format_bytes(single) +
                               " the device can allocate at once; reduce the image size, msaa or tessellation");
        }
    }
    if (f.device_bytes() > max_frame_device_bytes) {
        std::string parts = "colour " + format_bytes(f.color);
        if (f.msaa_color) parts += ", multisampled colour " + format_bytes(f.msaa_color);
        parts += ", depth " + format_bytes(f.depth) + ", readback " + format_bytes(f.readback) + ", meshes " +
                 format_bytes(f.meshes);
        if (f.textures) parts += ", textures " + format_bytes(f.textures);
        return input_error(source + ": the frame is too large: rendering " + size + " needs " +
                           format_bytes(f.device_bytes()) + " of device memory (" + parts + "), at most " +
                           format_bytes(max_frame_device_bytes) + "; reduce the image size, msaa or tessellation");
    }
    if (f.image > max_image_bytes)
        return input_error(source + ": the image is too large: " + size + " is " + format_bytes(f.image) + " as " +
                           (f.image == uint64_t(r.width) * uint64_t(r.height) * 16 ? "float" : "8-bit") +
                           " RGBA, at most " + format_bytes(max_image_bytes) + "; reduce the image size");
    if (f.light_evaluations > max_light_evaluations) {
        char count[32];
        std::snprintf(count, sizeof count, "%.2g", double(f.light_evaluations));
        return input_error(source + ": the frame is too much work: " + size + " needs " + count +
                           " light evaluations (shaded points x point lights, area lights expanded), at most " +
                           std::to_string(max_light_evaluations) +
                           "; reduce the image size, the lights' samples, or use gouraud or flat shading");
    }
    return Ok{};
}

Result<TilePlan> plan_tiles(const Scene& scene, const FrameData& data, bool float_target,
                            const DeviceMemoryLimits& device, uint32_t max_tile) {
    const uint32_t w = uint32_t(std::max(scene.render.width, 1)), h = uint32_t(std::max(scene.render.height, 1));
    const auto plan = [&](uint32_t tile) { return TilePlan{tile, (w + tile - 1) / tile, (h + tile - 1) / tile}; };
    uint32_t cap = max_tile > 0 ? std::max<uint32_t>(max_tile / 64 * 64, 64) : 0;
    if (cap == 0 || cap >= std::max(w, h)) {
        Status whole = check_frame_budget(scene, estimate_frame(scene, data, float_target), device);
        if (whole) return plan(std::max(w, h));
        cap = cap ? std::min(cap, 4096u) : 4096u;
    }
    Status last = Ok{};
    for (uint32_t tile = cap; tile >= 64; tile = tile > 256 ? tile / 2 : tile - 64) {
        last = check_frame_budget(scene, estimate_frame(scene, data, float_target, tile), device);
        if (last) return plan(tile);
        if (tile <= 256 && max_tile == 0) break; // smaller tiles would not change what is too big
    }
    return last.error();
}

} // namespace glint
