#include "accuracy/auto_quality.h"

#include "accuracy/sweep.h"
#include "truth/ground_truth.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace glint {

Result<AutoQualityChoice> choose_quality(Renderer& renderer, const Scene& scene, const AutoQualityOptions& opt) {
    auto t0 = std::chrono::steady_clock::now();
    bool area = std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.type == LightType::area; });
    bool procedural = std::any_of(scene.objects.begin(), scene.objects.end(), [](const Object& o) {
        return !std::holds_alternative<MeshShape>(o.shape) && !std::holds_alternative<ZigzagShape>(o.shape);
    });
    std::vector<int> levels = procedural ? opt.levels : std::vector<int>{0};
    std::vector<int> samples = area ? opt.samples : std::vector<int>{0};

    Scene probe = scene;
    probe.render.msaa = 1;
    double scale = double(opt.probe_size) / std::max(scene.render.width, scene.render.height);
    if (scale < 1) {
        probe.render.width = std::max(8, int(std::lround(scene.render.width * scale)));
        probe.render.height = std::max(8, int(std::lround(scene.render.height * scale)));
    }
    GroundTruth truth = render_ground_truth(probe);
    double covered_full = double(truth.stats.covered_pixels) * (double(scene.render.width) * scene.render.height) /
                          (double(probe.render.width) * probe.render.height);

    AutoQualityChoice best;
    auto probe_error = [&](const Configuration& c) -> Result<double> {
        auto img = renderer.render_float(apply_configuration(probe, c));
        if (!img) return img.error();
        ++best.probes;
        return error_against_truth(*img, truth, true, false).mean;
    };
    struct Candidate {
        Configuration config;
        double error, work;
    };
    std::vector<Candidate> candidates;
    const double limit = opt.tolerance * opt.margin;
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        int level = -1;
        for (int l : levels) {
            auto e = probe_error({shading, l, samples.back()});
            if (!e) return e.error();
            if (*e <= limit) {
                level = l;
                break;
            }
        }
        if (level < 0) continue;
        for (int n : samples) {
            Configuration c{shading, level, n};
            auto e = probe_error(c);
            if (!e) return e.error();
            if (*e > limit) continue;
            candidates.push_back({c, *e, work_estimate(apply_configuration(scene, c), covered_full)});
            break;
        }
    }
    best.candidates = candidates.size();
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.work < b.work; });
    Configuration most{Shading::phong, levels.back(), samples.back()};
    best.most_accurate_work = work_estimate(apply_configuration(scene, most), covered_full);
    best.met = false;
    if (!candidates.empty()) {
        Scene full = scene;
        full.render.msaa = 1;
        GroundTruth full_truth = render_ground_truth(full);
        for (const Candidate& c : candidates) {
            if (best.verifications >= size_t(opt.max_verifications)) break;
            auto img = renderer.render_float(apply_configuration(full, c.config));
            if (!img) return img.error();
            ++best.verifications;
            double e = error_against_truth(*img, full_truth, true, false).mean;
            if (e <= opt.tolerance) {
                best.config = c.config;
                best.probe_error = c.error;
                best.full_error = e;
                best.work = c.work;
                best.met = true;
                break;
            }
        }
    }
    if (!best.met) {
        best.config = most;
        best.work = best.most_accurate_work;
    }
    best.choose_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    char line[512];
    if (best.met)
        std::snprintf(line, sizeof line,
                      "chose %s: error %.3f/255 at full size (%.3f/255 at the probe; tolerance %.3f/255), %.1f%% of "
                      "the work of the most accurate configuration %s; %zu probes, %zu candidates, %zu full-size "
                      "checks; choosing took %.0f ms",
                      configuration_label(best.config).c_str(), best.full_error, best.probe_error, opt.tolerance,
                      100.0 * best.work / best.most_accurate_work, configuration_label(most).c_str(), best.probes,
                      best.candidates, best.verifications, best.choose_ms);
    else
        std::snprintf(line, sizeof line,
                      "no configuration met %.3f/255; using the most accurate, %s (%zu probes, %zu full-size checks, %.0f ms)",
                      opt.tolerance, configuration_label(most).c_str(), best.probes, best.verifications, best.choose_ms);
    best.reason = line;
    return best;
}

} // namespace glint
