#include "accuracy/sweep.h"

#include "metrics/metrics.h"

#include <algorithm>
#include <type_traits>

namespace glint {

namespace {

bool is_procedural(const Shape& s) {
    return !std::holds_alternative<MeshShape>(s) && !std::holds_alternative<ZigzagShape>(s);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

} // namespace

ErrorSummary error_against_truth(const ImageF& image, const GroundTruth& truth, bool exclude_silhouettes, bool ssim) {
    std::vector<uint8_t> mask;
    MetricOptions o;
    o.channels = 3;
    o.ssim = ssim;
    if (exclude_silhouettes) {
        mask = silhouette_mask(truth.object, truth.image.width, truth.image.height);
        o.mask = &mask;
    }
    Metrics m = compute_metrics(truth.image, image, o);
    return {m.overall.mean_abs * 255.0, m.overall.max_abs * 255.0, m.overall.psnr, m.ssim};
}

void mark_pareto(std::vector<SweepPoint>& points) {
    for (SweepPoint& p : points) {
        p.pareto = true;
        for (const SweepPoint& q : points) {
            bool no_worse = q.median_ms <= p.median_ms && q.mean_error <= p.mean_error;
            bool better = q.median_ms < p.median_ms || q.mean_error < p.mean_error;
            if (&q != &p && no_worse && better) {
                p.pareto = false;
                break;
            }
        }
    }
}

Result<SweepResult> run_sweep(Renderer& renderer, const Scene& scene, const SweepOptions& options,
                              const std::function<void(size_t, size_t)>& progress) {
    SweepResult result;
    result.has_area_lights =
        std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.type == LightType::area; });
    result.has_procedural_shapes =
        std::any_of(scene.objects.begin(), scene.objects.end(), [](const Object& o) { return is_procedural(o.shape); });
    std::vector<int> levels = result.has_procedural_shapes ? options.levels : std::vector<int>{0};
    std::vector<int> samples = result.has_area_lights ? options.samples : std::vector<int>{0};
    if (levels.empty()) levels = {0};
    if (samples.empty()) samples = {0};
    result.has_shadows = scene_has_shadows(scene);
    std::vector<int> resolutions{0}, filters{-1};
    std::vector<double> biases{-1};
    if (result.has_shadows) {
        if (!options.shadow_resolutions.empty()) resolutions = options.shadow_resolutions;
        if (!options.shadow_filters.empty()) {
            filters.clear();
            for (ShadowFilter f : options.shadow_filters) filters.push_back(int(f));
        }
        if (!options.shadow_biases.empty()) biases = options.shadow_biases;
    }
    // The grid in a fixed order (shading, level, samples, resolution, filter, bias: the last varies
    // fastest), so the CSV's rows come out the same way every run.
    std::vector<Configuration> grid;
    for (Shading shading : options.shadings)
        for (int level : levels)
            for (int n : samples)
                for (int res : resolutions)
                    for (int filter : filters)
                        for (double bias : biases) grid.push_back({shading, level, n, res, filter, bias});

    Scene base = scene;
    base.render.msaa = 1; // the truth samples pixel centres; so do the configurations
    // Silhouette pixels hold their coverage (4x4 rays) so that the image-scope error means what a
    // viewer sees; the interior error leaves them out either way.
    TruthOptions to = options.truth;
    to.coverage_samples = std::max(to.coverage_samples, 4);
    GroundTruth truth = render_ground_truth(base, to);
    result.truth_ms = truth.stats.ms;
    double covered = double(truth.stats.covered_pixels);

    size_t total = grid.size(), done = 0;
    for (const Configuration& config : grid) {
        SweepPoint p;
        p.config = config;
        Scene s = apply_configuration(base, p.config);
        if (Status st = renderer.prepare(s, Renderer::Target::rgba8); !st) return st.error();
        if (auto warm = renderer.draw8(); !warm) return warm.error(); // pays the shader JIT
        std::vector<double> times;
        for (int f = 0; f < std::max(1, options.frames); ++f) {
            if (auto img = renderer.draw8(); !img) return img.error();
            times.push_back(renderer.stats().draw_ms);
        }
        p.median_ms = median(times);
        auto img = renderer.render_float(s);
        if (!img) return img.error();
        ErrorSummary e = error_against_truth(*img, truth, options.exclude_silhouettes);
        p.mean_error = e.mean;
        p.max_error = e.max;
        p.psnr = e.psnr;
        p.ssim = e.ssim;
        p.image_error = error_against_truth(*img, truth, false, false).mean;
        p.work = work_estimate(s, covered);
        p.shadow_work = shadow_work(s, covered);
        result.points.push_back(p);
        if (progress) progress(++done, total);
    }
    mark_pareto(result.points);
    result.truth = std::move(truth);
    return result;
}

} // namespace glint
