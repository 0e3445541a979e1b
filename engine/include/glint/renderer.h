// The Vulkan renderer: Scene in, image out. One Renderer holds one device and is reused across
// frames and scenes; pipelines are built for the variants a scene uses, on first use, and cached.
//
//   auto renderer = glint::Renderer::create({});          // lavapipe unless told otherwise
//   auto image = renderer.value()->render(scene);          // Result<Image8>
//
// prepare() + draw() split the work for callers that time or repeat frames: prepare uploads the
// scene and builds its pipeline; draw renders and reads back.
#pragma once

#include <glint/device.h>
#include <glint/image.h>
#include <glint/result.h>
#include <glint/scene.h>

#include <filesystem>
#include <memory>

namespace glint {

struct RendererOptions {
    DeviceOptions device;
    bool pipeline_cache = true;      // persist VkPipelineCache (not on lavapipe: see pipeline.h)
    std::filesystem::path cache_dir; // empty: vk::default_cache_dir()
    // Render in tiles of at most this many pixels a side (rounded down to a multiple of 64, at
    // least 64), each into small targets, read back into the one image: less device memory, and
    // the untiled frame's bytes except a few values per 10^5 that move by 1/255 (lavapipe's
    // interpolation is relative to the framebuffer's origin; tests/tiled_render_test.cpp). 0: tiles
    // only when a whole frame's targets would not fit the device (render/resource_budget.h).
    uint32_t max_tile = 0;
};

struct FrameStats {
    double prepare_ms = 0; // scene upload and pipeline lookup/creation
    double draw_ms = 0;    // record, submit, wait for the GPU, readback copy into the Image
    uint32_t triangles = 0;
    uint32_t lights = 0;           // punctual lights after area expansion
    bool pipeline_created = false; // this prepare built a new pipeline (else it came from the cache)
    uint32_t light_rects = 1;      // draws the image is split into by light culling (1: none)
    uint32_t tiles = 1;            // render passes the image was drawn in (1: untiled)
    uint32_t pipelines_used = 1;   // pipeline variants a frame draws with
    double lights_per_pixel = 0;   // light evaluations per pixel after culling (Phong), tile average
    uint32_t shadow_layers = 0;    // shadow-map layers drawn per frame (0: no light casts)
};

// Where Renderer::create's time went, in ms (see vk/context.h for what each step does).
struct StartupStats {
    double instance_ms = 0;  // vkCreateInstance
    double enumerate_ms = 0; // vkEnumeratePhysicalDevices and device properties
    double device_ms = 0;    // vkCreateDevice
};

class Renderer {
public:
    static Result<std::unique_ptr<Renderer>> create(const RendererOptions& options);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Renders to 8-bit RGBA (UNORM, or sRGB-encoded when scene.render.srgb).
    Result<Image8> render(const Scene& scene);
    // Renders to float RGBA (linear, clamped to [0,1] like the 8-bit path). Both float renders
    // apply the scene's exposure and tone map first (RenderSettings::exposure, tone_map).
    Result<ImageF> render_float(const Scene& scene);
    // Renders to float RGBA without the clamp (HDR, for EXR and PFM): with 0 EV and no tone map a
    // light that gives 5 gives 5; where render_float has a value in (0,1) this has the same one.
    Result<ImageF> render_hdr(const Scene& scene);

    // rgba32f_hdr: the float target without the clamp (render_hdr).
    enum class Target { rgba8, rgba32f, rgba32f_hdr };
    Status prepare(const Scene& scene, Target target);
    // Draws the prepared scene; the image type must match the prepared target (draw_float for
    // either float target).
    Result<Image8> draw8();
    Result<ImageF> draw_float();

    const FrameStats& stats() const;
    StartupStats startup() const;
    const DeviceInfo& device() const;
    // Validation messages (warnings and errors) seen so far; tests require 0.
    uint32_t validation_messages() const;
    // Number of distinct pipelines built so far.
    size_t pipeline_count() const;

    struct Impl;

private:
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace glint
