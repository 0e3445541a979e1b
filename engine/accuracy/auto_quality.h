// `--quality auto`: the cheapest configuration (shading mode, tessellation level, area-light
// samples) whose error against the ground truth stays under a tolerance. "Model no more than a
// scene needs."
//
// How it chooses, cheaply: the scene is probed at low resolution (longest side `probe_size`)
// against a ground truth of the same size. For each shading mode it finds the coarsest level that
// passes with the most samples, then the fewest samples that pass at that level (the two errors
// add up roughly independently), so it renders about modes x (levels + samples) small images.
// The passing configurations are ranked by work_estimate() at the full size, and the cheapest is
// verified once at the full size against the full-size truth: errors concentrated near edges and
// silhouettes do not scale with resolution, so a probe can pass a configuration the full image
// fails. A failed verification moves on to the next candidate (at most `max_verifications`).
#pragma once

#include "accuracy/configuration.h"

#include <glint/renderer.h>

#include <string>
#include <vector>

namespace glint {

struct AutoQualityOptions {
    double tolerance = 1.0; // mean abs error vs truth, 1/255 units, RGB, silhouettes excluded
    double margin = 0.8;          // probes must reach tolerance * margin
    int probe_size = 128;
    int max_verifications = 4;
    std::vector<int> levels{4, 8, 16, 32, 64, 128};
    std::vector<int> samples{1, 2, 4, 8, 16, 32, 64};
};

struct AutoQualityChoice {
    Configuration config;
    double probe_error = 0;       // of the chosen configuration, 1/255 units
    double full_error = 0;        // of the chosen configuration at full size (the verification)
    double work = 0;              // work_estimate at full size
    double most_accurate_work = 0;// phong, finest level, most samples
    size_t probes = 0;            // small renders made
    size_t candidates = 0;        // configurations that passed the probe
    size_t verifications = 0;     // full-size checks made
    double choose_ms = 0;         // cost of choosing (truth + probes)
    bool met = true;              // false: nothing passed; the most accurate configuration is returned
    std::string reason;           // one line for a person
};

Result<AutoQualityChoice> choose_quality(Renderer& renderer, const Scene& scene, const AutoQualityOptions& options);

} // namespace glint
