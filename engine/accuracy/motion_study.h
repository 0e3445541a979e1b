// A motion study: renders every frame of a motion path (accuracy/motion.h) in each configuration
// and as the ground truth, and measures each configuration's frame-to-frame stability against the
// truth (accuracy/stability_metrics.h). `glint motion` and tests/motion_test.cpp call it.
#pragma once

#include "accuracy/configuration.h"
#include "accuracy/motion.h"
#include "accuracy/stability_metrics.h"
#include "truth/ground_truth.h"

#include <glint/renderer.h>
#include <glint/result.h>

#include <functional>
#include <string>
#include <vector>

namespace glint {

struct MotionOptions {
    // Shading x tessellation level (configuration.h; area_samples 0 keeps the scene's counts).
    std::vector<Configuration> configs = {{Shading::flat, 0, 0}, {Shading::gouraud, 0, 0}, {Shading::phong, 0, 0}};
    int strip_frames = 8; // frames kept for the image strip, evenly spaced, first and last included; 0: none
    TruthOptions truth;
};

struct MotionStudy {
    std::vector<Configuration> configs;
    std::vector<StabilityMeter> meters;     // one per config, same order
    std::vector<int> strip_frames;          // frame numbers kept
    std::vector<std::vector<Image8>> strip; // [0]: truth, [1 + i]: configs[i]; one image per kept frame
    double truth_ms = 0;                    // all frames
    double render_ms = 0;                   // all frames and configurations (prepare + draw)
};

// The scene is rendered with msaa 1 (the truth samples pixel centres). `progress(done, total)` is
// called after each frame.
Result<MotionStudy> run_motion_study(Renderer& renderer, const Scene& scene, const MotionPath& path,
                                     const MotionOptions& options, const std::function<void(int, int)>& progress = {});

} // namespace glint
