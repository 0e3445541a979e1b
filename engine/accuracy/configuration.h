// A rendering configuration: the knobs that trade accuracy for speed (shading mode, tessellation
// of procedural shapes, area-light sample count), applied to a scene, and a deterministic model of
// what it costs.
#pragma once

#include "scene/shading_names.h" // shading_name, for labels
#include "scene/tessellation_level.h"

#include <glint/scene.h>

#include <string>

namespace glint {

struct Configuration {
    Shading shading = Shading::phong;
    int tessellation = 0; // level L (see retessellate); 0 keeps the scene's own tessellation
    int area_samples = 0; // per area light; 0 keeps the scene's own counts
};

// The scene with the configuration applied.
Scene apply_configuration(const Scene& scene, const Configuration& config);

// Short label for charts: "P32 s8" = Phong, level 32, 8 area samples ("-" for the scene's own).
std::string configuration_label(const Configuration& config);
// "phong" when every object has the scene's mode, else e.g. "mixed (2 flat, 2 gouraud, 1 phong)".
std::string shading_summary(const Scene& scene);

// Work model (deterministic, in units of one lighting evaluation of one light): the model
// evaluations a variant pays for (flat: 3 per triangle: the model runs once, at the triangle's lit
// corner, but llvmpipe shades vertices in SIMD lanes that all run the branch when one takes it;
// Gouraud: once per vertex; Phong: once per covered pixel; each times the punctual light count) plus rasterisation (0.1
// per covered pixel, 1 per triangle). It ranks configurations by cost for --quality auto and for tests; measured times
// are reported beside it. `covered_pixels` comes from a probe (the ground truth's coverage).
double work_estimate(const Scene& configured, double covered_pixels);

} // namespace glint
