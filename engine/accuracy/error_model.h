// Predicted error of every per-object and per-light choice, without rendering: the estimator
// behind `--quality auto`.
//
// The image error is the mean over all pixels of |render - truth| (RGB, 1/255 units), so it can
// be estimated without rendering an image: evaluate the CPU twin of the pipeline
// (truth/pipeline_reference.h's rules: flat at the polygon's centroid, Gouraud at its vertices,
// Phong per pixel) and the truth at M pixels drawn stratified over the full-size image, and
// average. The estimate is unbiased, and its standard error falls as 1/sqrt(M) whatever the
// scene; closed-form bounds (facet angle against the lobe width 1/sqrt(n), sample spacing against
// distance) are upper bounds that can be far from the error a scene actually shows, so they
// cannot predict it within a factor of 2.
//
// The error splits into terms that each depend on one choice:
//   - per object and (mode, level): at each sampled pixel the object takes part in (the truth
//     sees it, or its polygons cover one of the render's samples), the twin's colour against the
//     exact surface shaded with the same point lights; at silhouette pixels ("image" scope) the
//     truth averages k x k rays (pixel coverage) and the render its 1 or 4 MSAA samples;
//   - per area light and sample count N: the N-point sum against the light's integral at the
//     sampled surface points.
// Their sum bounds the estimate of the total (triangle inequality), which the chooser keeps
// under the tolerance. Shared edges count for both objects, so the bound is conservative there.
#pragma once

#include "truth/ground_truth.h"

#include <glint/image.h>
#include <glint/scene.h>

#include <string>
#include <vector>

namespace glint {

struct ErrorModelOptions {
    int pixels = 4096;        // sampled pixels, one per cell of a sqrt(M) x sqrt(M) grid
    int coverage_samples = 4; // per axis, the truth's rays at silhouette pixels (image scope)
    bool image_scope = true;  // false: silhouette pixels are left out ("interior")
    std::vector<int> levels{4, 8, 16, 32, 64, 128};
    std::vector<int> light_samples{1, 2, 4, 8, 16, 32, 64};
    int threads = 0;
    TruthOptions truth;
};

struct ObjectOption {
    Shading shading = Shading::phong;
    int level = 0;     // 0: the object's own tessellation (meshes, zigzags)
    double error = 0;  // contribution to the image's mean error, 1/255
    double points = 0; // lighting evaluation points (flat: polygons, Gouraud: vertices, Phong: pixels)
    double triangles = 0;
};

struct ObjectErrors {
    std::string name;
    double pixels = 0; // full-size pixels it covers (estimated)
    std::vector<ObjectOption> options;
};

struct LightOption {
    int samples = 1;
    double error = 0; // contribution to the image's mean error, 1/255
};

struct LightErrors {
    size_t light = 0; // index in scene.lights
    std::vector<LightOption> options;
};

struct SampledPixel {
    int x = 0, y = 0;
    bool edge = false;            // a silhouette pixel (supersampled truth in image scope)
    uint32_t object = UINT32_MAX; // the truth's object at the centre
};

struct ErrorModel {
    std::vector<ObjectErrors> objects; // one per scene object
    std::vector<LightErrors> lights;   // one per area light
    std::vector<SampledPixel> samples; // the pixels used (kept for verification)
    double weight = 0;                 // each sample's share of the image mean (1/M)
    int msaa = 1;
    double fixed_lights = 0; // point, spot and directional lights (not chosen)
    double ms = 0;
};

// `scene` with its objects' own shapes (their tessellation levels are varied from the shape).
ErrorModel predict_errors(const Scene& scene, int msaa, const ErrorModelOptions& options = {});

// The truth at the sampled pixels (integrated area lights, coverage at edges in image scope),
// clamped, RGB.
std::vector<dvec3> sampled_truth(const Scene& scene, const ErrorModel& model, const ErrorModelOptions& options);

// A render's mean error at the sampled pixels against sampled_truth (1/255), and per object (by
// the truth's object at each sampled pixel).
double sampled_error(const ImageF& image, const ErrorModel& model, const std::vector<dvec3>& truth,
                     std::vector<double>* per_object = nullptr);

} // namespace glint
