// Speed against accuracy: a scene rendered in every configuration of a grid (shading mode x
// tessellation level x area-light samples, and for a scene with shadows x shadow-map resolution x
// filter x bias), each timed and measured against the ground truth.
#pragma once

#include "accuracy/configuration.h"
#include "truth/ground_truth.h"

#include <glint/renderer.h>

#include <functional>
#include <string>
#include <vector>

namespace glint {

struct SweepOptions {
    std::vector<Shading> shadings{Shading::flat, Shading::gouraud, Shading::phong};
    std::vector<int> levels{4, 8, 16, 32, 64};
    std::vector<int> samples{1, 2, 4, 8, 16, 32};
    // Shadow-map axes; empty keeps the scene's own setting (one point on that axis). They apply
    // only when some light casts shadows (scene_has_shadows).
    std::vector<int> shadow_resolutions; // texels per side, e.g. 256, 512, 1024, 2048
    std::vector<ShadowFilter> shadow_filters;
    std::vector<double> shadow_biases; // constant bias, texels
    int frames = 5;                    // timed warm frames per configuration (median reported)
    bool exclude_silhouettes = true;
    TruthOptions truth;
};

struct SweepPoint {
    Configuration config;
    double median_ms = 0;   // warm frame: record + submit + wait + readback (RGBA8)
    double mean_error = 0;  // mean abs error vs truth, in 1/255 units (RGB, silhouettes excluded)
    double max_error = 0;   // in 1/255 units
    double image_error = 0; // mean abs error over every pixel, silhouettes against their coverage
    double psnr = 0, ssim = 0;
    double work = 0;        // work_estimate()
    double shadow_work = 0; // its shadow-map share (shadow_work())
    bool pareto = false;    // no other point is both faster and more accurate
};

struct SweepResult {
    std::vector<SweepPoint> points;
    double truth_ms = 0;
    bool has_area_lights = false, has_procedural_shapes = false, has_shadows = false;
    GroundTruth truth; // at the scene's size, 1x, silhouettes with their coverage
};

// The grid collapses where a scene has nothing to vary (no area lights: samples; no procedural
// shapes: levels; no casting light: the shadow axes). `progress(done, total)` is called after each configuration.
Result<SweepResult> run_sweep(Renderer& renderer, const Scene& scene, const SweepOptions& options,
                              const std::function<void(size_t, size_t)>& progress = {});

// Marks the Pareto front (minimising median_ms and mean_error).
void mark_pareto(std::vector<SweepPoint>& points);

// Error of a float render against the truth: mean/max in 1/255 units over RGB, silhouettes excluded.
struct ErrorSummary {
    double mean = 0, max = 0, psnr = 0, ssim = 0;
};
ErrorSummary error_against_truth(const ImageF& image, const GroundTruth& truth, bool exclude_silhouettes = true,
                                 bool ssim = true);

} // namespace glint
