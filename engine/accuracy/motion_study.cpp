#include "accuracy/motion_study.h"

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

std::vector<int> evenly_spaced(int count, int frames) {
    std::vector<int> kept;
    count = std::min(count, frames);
    for (int j = 0; j < count; ++j) {
        int k = count == 1 ? 0 : int(std::lround(double(j) * (frames - 1) / (count - 1)));
        if (kept.empty() || kept.back() != k) kept.push_back(k);
    }
    return kept;
}

} // namespace

Result<MotionStudy> run_motion_study(Renderer& renderer, const Scene& scene, const MotionPath& path,
                                     const MotionOptions& options, const std::function<void(int, int)>& progress) {
    if (Status s = check_motion(scene, path); !s) return s.error();
    if (options.configs.empty()) return input_error("motion: no configuration to render");
    Scene base = scene;
    base.render.msaa = 1;
    MotionStudy study;
    study.configs = options.configs;
    for (size_t i = 0; i < options.configs.size(); ++i) study.meters.emplace_back(base.render.background);
    study.strip_frames = evenly_spaced(std::max(0, options.strip_frames), path.frames);
    study.strip.resize(options.configs.size() + 1);
    size_t next_strip = 0;
    for (int k = 0; k < path.frames; ++k) {
        Scene s = scene_at_frame(base, path, k);
        GroundTruth truth = render_ground_truth(s, options.truth);
        study.truth_ms += truth.stats.ms;
        TruthFrame tf = make_truth_frame(truth);
        bool keep = next_strip < study.strip_frames.size() && study.strip_frames[next_strip] == k;
        if (keep) study.strip[0].push_back(to_image8(truth.image));
        for (size_t i = 0; i < options.configs.size(); ++i) {
            auto img = renderer.render_float(apply_configuration(s, options.configs[i]));
            if (!img) return img.error();
            study.render_ms += renderer.stats().prepare_ms + renderer.stats().draw_ms;
            study.meters[i].add(*img, tf);
            if (keep) study.strip[i + 1].push_back(to_image8(*img));
        }
        if (keep) ++next_strip;
        if (progress) progress(k + 1, path.frames);
    }
    return study;
}

} // namespace glint
