// A rendering configuration: the knobs that trade accuracy for speed (shading mode, tessellation
// of procedural shapes, area-light sample count, and for a scene with shadows the shadow maps'
// resolution, filter and constant bias), applied to a scene, and a deterministic model of what it
// costs.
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
    // Shadow maps (render.shadows; they change nothing in a scene whose lights cast none):
    int shadow_resolution = 0; // texels per side; 0 keeps the scene's
    int shadow_filter = -1;    // a ShadowFilter; -1 keeps the scene's
    double shadow_bias = -1;   // constant bias in texels; < 0 keeps the scene's
};

// The scene with the configuration applied.
Scene apply_configuration(const Scene& scene, const Configuration& config);

// Short label for charts: "P32 s8" = Phong, level 32, 8 area samples ("-" for the scene's own);
// shadow axes that are set follow: "P32 r512 pcf b1" (resolution, filter, bias).
std::string configuration_label(const Configuration& config);
// "phong" when every object has the scene's mode, else e.g. "mixed (2 flat, 2 gouraud, 1 phong)".
std::string shading_summary(const Scene& scene);

// Work model (deterministic, in units of one lighting evaluation of one light): the model
// evaluations a variant pays for (flat: 3 per triangle: the model runs once, at the triangle's lit
// corner, but llvmpipe shades vertices in SIMD lanes that all run the branch when one takes it;
// Gouraud: once per vertex; Phong: once per covered pixel; each times the punctual light count) plus rasterisation (0.1
// per covered pixel, 1 per triangle). It ranks configurations by cost for --quality auto and for tests; measured times
// are reported beside it. `covered_pixels` comes from a probe (the ground truth's coverage).
// With shadows, shadow_work() is added.
double work_estimate(const Scene& configured, double covered_pixels);

// Depth layers the scene's shadow plan draws (0 without shadows), and its casting punctual lights.
struct ShadowLayerCount {
    int layers = 0, casting_lights = 0;
};
ShadowLayerCount count_shadow_layers(const Scene& scene);

// The shadow maps' share of the work model, in the unit of --quality auto's (one Phong light
// evaluation at one pixel): per depth layer (one for a directional or narrow spot light, six for a
// point light, a wide spot or each area-light cube) kShadowTexel per texel cleared and rasterised
// plus kShadowTriangle per triangle drawn into it, and per lighting evaluation of a casting light
// kShadowLookup (projecting the point and reading its layer) plus kShadowTap per depth tap of the
// filter (none 1, pcf 9, smooth 16). Fitted by bench/fit_shadow_work.py to glint_shadow_bench,
// each frame against its shadowless peer in the same run (docs/shadow-speed.md). 0 when no light
// casts.
inline constexpr double kShadowTexel = 0.023, kShadowTriangle = 23.0, kShadowLookup = 2.5, kShadowTap = 0.11;
double shadow_work(const Scene& configured, double covered_pixels);
// The same term from its parts: `triangles` drawn into every layer, `evaluations_per_light`
// lighting evaluations of each casting light.
double shadow_pass_work(const ShadowLayerCount& n, int resolution, ShadowFilter filter, double triangles,
                        double evaluations_per_light);

} // namespace glint
