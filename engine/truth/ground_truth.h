// The ground truth: what the local illumination model gives on the exact surfaces, with area
// lights integrated over their area instead of sampled. Double precision, no Vulkan. Same camera,
// pixel centres and output conventions as the GPU path, so images compare pixel for pixel.
//
// Area lights: the N-sample approximation (each sample with 1/N of the light's colours) tends,
// for every pattern, to the mean of the point-light contribution over the light's area. The truth
// computes that mean with tensor Gauss-Legendre rules of doubling order (8, 16, 32, ...) until two
// successive orders differ by less than `tolerance` in every channel, so the result does not
// depend on any sample pattern under test.
//
// Shadows (scene_has_shadows): a casting light reaches a point when a shadow ray says so
// (truth/shadow_rays.h). For an area light that casts, the visibility of each point of the light
// is inside the integral, which then has discontinuities; it is integrated adaptively instead
// (truth/adaptive_quadrature.h) to `shadow_tolerance`. Lights that cast nothing are computed as
// without shadows, with the same numbers.
#pragma once

#include <glint/image.h>
#include <glint/scene.h>

#include "scene/camera.h"
#include "truth/exact_surfaces.h"

#include <memory>

#include <vector>

namespace glint {

struct TruthOptions {
    double tolerance = 1e-6; // convergence of each area-light integral, per channel
    int max_order_1d = 1024; // line lights
    int max_order_2d = 256;  // rect and disk lights (per axis)
    int threads = 0;         // 0: all cores
    int teapot_tessellation = 64;
    // Area lights that cast: the adaptive integral's bound on the sum of its cells' error
    // estimates, per channel of the unclamped colour (1/20 of a display step of 1/255), and the
    // most cells it may use (then it counts as unconverged).
    double shadow_tolerance = 2e-4;
    size_t max_shadow_cells = 4096;
    // > 1: pixels on a silhouette (silhouette_mask) are supersampled with k x k stratified rays,
    // so the truth holds each edge pixel's coverage-weighted colour ("image" tolerance scope).
    // 1: one ray through each pixel centre.
    int coverage_samples = 1;
};

struct TruthStats {
    double ms = 0;
    size_t covered_pixels = 0;
    size_t unconverged = 0; // area-light integrals that hit the maximum order
    size_t integrals = 0;
    int highest_order = 0;
    size_t shadow_integrals = 0;   // of `integrals`: adaptive ones (area lights that cast)
    size_t shadow_evaluations = 0; // their integrand evaluations (a shadow ray each where N.L > 0)
    size_t most_cells = 0;         // the most cells one adaptive integral used
};

struct GroundTruth {
    ImageF image;                 // surfaces through display_color (exposure, tone map, clamp), alpha 1
    std::vector<uint32_t> object; // per pixel: object index, UINT32_MAX for background
    TruthStats stats;
    int coverage_samples = 1;   // per axis at silhouettes (TruthOptions::coverage_samples)
    size_t coverage_pixels = 0; // pixels supersampled
};

// The truth of single rays and pixels, for estimators that need it at a few pixels only
// (accuracy/error_model.h). Thread-safe once constructed; keeps a reference to `scene`.
class TruthSampler {
public:
    TruthSampler(const Scene& scene, const TruthOptions& options = {});
    ~TruthSampler();
    // Unclamped colour along a ray; *object is the object hit or UINT32_MAX (background).
    dvec3 colour(const Ray& ray, uint32_t* object) const;
    // The exact surface a ray hits, and the integrated contribution there of the k-th area light
    // (area_light(k) is its index in scene.lights), unclamped.
    SurfaceHit hit(const Ray& ray) const;
    dvec3 area_integral(size_t k, const Ray& ray, const SurfaceHit& hit) const;
    size_t area_count() const;
    // The exact surfaces it traces (for shadow rays: truth/shadow_rays.h).
    const ExactScene& exact() const;
    size_t area_light(size_t k) const;
    // Pixel (x, y) as render_ground_truth gives it: clamped, through the centre, or averaged over
    // k x k stratified rays when coverage_samples = k > 1; *object is the centre ray's object.
    dvec3 pixel(int x, int y, int coverage_samples, uint32_t* object) const;
    size_t unconverged() const;
    size_t integrals() const;
    int highest_order() const;
    size_t shadow_integrals() const;
    size_t shadow_evaluations() const;
    size_t most_cells() const;

private:
    struct State;
    std::unique_ptr<State> s_;
};

GroundTruth render_ground_truth(const Scene& scene, const TruthOptions& options = {});

// 1 where a pixel's 3x3 neighbourhood holds more than one object or the background: coverage
// differs there between a rasteriser and a ray caster, not shading (metrics can exclude them).
std::vector<uint8_t> silhouette_mask(const std::vector<uint32_t>& object, int width, int height);

} // namespace glint
