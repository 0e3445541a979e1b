#include "render/resource_budget.h"

#include <algorithm>
#include <cstdio>

namespace glint {

FrameFootprint estimate_frame(const Scene& scene, const FrameData& data, bool float_target) {
    const RenderSettings& r = scene.render;
    const uint64_t pixels = uint64_t(std::max(r.width, 0)) * uint64_t(std::max(r.height, 0));
    const uint64_t samples = r.msaa == 4 ? 4 : 1;
    const uint64_t bpp = float_target ? 16 : 4;
    FrameFootprint f;
    f.color = pixels * bpp;
    f.msaa_color = samples > 1 ? pixels * bpp * samples : 0;
    f.depth = pixels * 4 * samples;
    f.readback = pixels * bpp;
    f.meshes = data.vertices.size() * sizeof(gpu::Vertex) + data.indices.size() * sizeof(uint32_t) +
               data.flat_vertices.size() * sizeof(gpu::FlatVertex) + data.flat_indices.size() * sizeof(uint32_t);
    f.other = data.lights.size() * sizeof(gpu::GlintLight) + data.materials.size() * sizeof(gpu::GlintMaterial);
    const uint64_t lights = std::max<uint64_t>(data.counts.total(), 1);
    uint64_t points = 0;
    switch (r.shading) {
    case Shading::phong: points = pixels * samples; break;
    case Shading::gouraud: points = data.vertices.size(); break;
    case Shading::flat: points = data.flat_indices.size() / 3; break; // at most one per triangle
    }
    f.light_evaluations = points * lights;
    return f;
}

uint64_t largest_device_local_heap(const VkPhysicalDeviceMemoryProperties& memory) {
    uint64_t best = 0;
    for (uint32_t i = 0; i < memory.memoryHeapCount && i < VK_MAX_MEMORY_HEAPS; ++i)
        if (memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) best = std::max<uint64_t>(best, memory.memoryHeaps[i].size);
    return best;
}

std::string format_bytes(uint64_t bytes) {
    char buf[32];
    if (bytes >= (uint64_t(1) << 30)) std::snprintf(buf, sizeof buf, "%.1f GiB", double(bytes) / double(uint64_t(1) << 30));
    else if (bytes >= (uint64_t(1) << 20)) std::snprintf(buf, sizeof buf, "%.0f MiB", double(bytes) / double(1 << 20));
    else std::snprintf(buf, sizeof buf, "%.0f KiB", double(bytes) / 1024.0);
    return buf;
}

Status check_frame_budget(const Scene& scene, const FrameFootprint& f, uint64_t device_heap_bytes) {
    const RenderSettings& r = scene.render;
    const std::string source = scene.source.empty() ? std::string("the scene") : scene.source.string();
    const std::string size = std::to_string(r.width) + "x" + std::to_string(r.height) +
                             (r.msaa == 4 ? " with msaa 4" : "");
    uint64_t limit = max_frame_device_bytes;
    std::string limit_why = "glint's limit for one frame";
    if (device_heap_bytes > 0 && device_heap_bytes / 4 * 3 < limit) {
        limit = device_heap_bytes / 4 * 3;
        limit_why = "3/4 of the device's memory";
    }
    if (f.device_bytes() > limit) {
        std::string parts = "colour " + format_bytes(f.color);
        if (f.msaa_color) parts += ", multisampled colour " + format_bytes(f.msaa_color);
        parts += ", depth " + format_bytes(f.depth) + ", readback " + format_bytes(f.readback) + ", meshes " +
                 format_bytes(f.meshes);
        return input_error(source + ": the frame is too large: rendering " + size + " needs " +
                           format_bytes(f.device_bytes()) + " of device memory (" + parts + "), at most " +
                           format_bytes(limit) + " (" + limit_why + "); reduce the image size, msaa or tessellation");
    }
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

} // namespace glint
