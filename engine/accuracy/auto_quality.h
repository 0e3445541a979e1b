// `--quality auto`: per object a shading mode and tessellation level, per area light a sample
// count, and for the frame 1x or 4x MSAA, whose predicted image error stays under a tolerance
// at the least predicted work. "Model no more than a scene needs", literally.
//
// How it chooses (accuracy/error_model.h): the error of every option is predicted at sampled
// pixels of the full-size image, without rendering. The choice minimises
//   work = sum over objects of (lights * evaluation points + 0.1 * pixels + triangles)
//          (+ 0.5 per image pixel with MSAA 4)
// subject to sum of predicted errors <= margin * tolerance, by a Lagrangian search (each object
// and light takes the option minimising work + lambda * error; lambda is bisected). The choice is
// rendered once at full size and verified at the sampled pixels against the truth there; if it
// fails, the object with the largest measured error moves to its next more accurate option and
// the frame is rendered again (at most max_repairs times). The verified render is returned.
//
// Shadows: when some light casts, the frame's shadow-map resolution and filter are chosen too.
// Each (resolution, filter) candidate is predicted as a whole (the error model runs on the scene
// with that setting, so its shadow-map error is in every option it predicts) and planned as
// above; the frame's work adds the shadow passes and lookups (configuration.h's shadow weights).
// Candidates are visited cheapest shadow layers first; one whose lower bound (the least work any
// plan can have, plus its shadow term at the fewest triangles and points any plan can have)
// cannot beat the best total so far is not predicted. The least total work that meets the target
// wins (ties: the earlier candidate), so the choice is deterministic. The scene's bias, slope bias and area sharing
// stay.
#pragma once

#include "accuracy/configuration.h"
#include "accuracy/error_model.h"

#include <glint/renderer.h>

#include <string>
#include <vector>

namespace glint {

struct AutoQualityOptions {
    double tolerance = 1.0;  // mean abs error vs the truth, 1/255 units, RGB
    bool image_scope = true; // false: silhouette pixels excluded ("interior", the old definition)
    double margin = 0.8;     // the prediction must reach tolerance * margin
    int max_repairs = 3;
    bool try_msaa = true; // image scope: consider 4x MSAA where it is the cheapest way to meet E
    // With shadows: the shadow-map settings considered (empty: keep the scene's own).
    std::vector<int> shadow_resolutions{256, 512, 1024, 2048};
    std::vector<ShadowFilter> shadow_filters{ShadowFilter::none, ShadowFilter::pcf, ShadowFilter::smooth};
    ErrorModelOptions model;
};

struct ObjectChoice {
    std::string name;
    Shading shading = Shading::phong;
    int level = 0;        // 0: the object's own tessellation
    double predicted = 0; // its contribution to the image error, 1/255
    double measured = 0;  // at the sampled pixels of the verified render
    double work = 0;
    std::string why;
};

struct LightChoice {
    size_t light = 0;
    int samples = 0;
    double predicted = 0;
};

struct AutoQualityChoice {
    std::vector<ObjectChoice> objects;
    std::vector<LightChoice> lights;
    int msaa = 1;
    // Shadow maps (only when the scene has shadows; otherwise shadows is false and the scene's own
    // settings are kept).
    bool shadows = false;
    int shadow_resolution = 0;
    ShadowFilter shadow_filter = ShadowFilter::pcf;
    double shadow_work = 0;       // the shadow passes' and lookups' share of `work`
    size_t shadow_candidates = 0; // (resolution, filter) pairs predicted
    std::string shadow_why;       // the cheaper shadow settings passed over, and why
    double predicted = 0;         // sum of the chosen options' predicted errors
    double measured = 0;          // the verified render at the sampled pixels
    double work = 0;
    double uniform_work = 0; // cheapest uniform configuration predicted to meet E (0: none)
    std::string uniform_label;
    double most_accurate_work = 0; // phong, finest level, most samples
    size_t repairs = 0;
    double predict_ms = 0, verify_ms = 0, choose_ms = 0;
    bool met = true;    // false: nothing met E; the most accurate choice is returned
    ImageF image;       // the verified render (float, full size)
    ErrorModel model;   // every option's prediction (for --json and for tests)
    std::string reason; // lines for a person
};

Result<AutoQualityChoice> choose_quality(Renderer& renderer, const Scene& scene, const AutoQualityOptions& options);

// The scene with the choice applied (per-object shading and shape, per-light samples, msaa, and
// the shadow maps' resolution and filter when the choice has shadows).
Scene apply_choice(const Scene& scene, const AutoQualityChoice& choice);

} // namespace glint
