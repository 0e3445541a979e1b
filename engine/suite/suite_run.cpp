#include "suite/suite_run.h"

#include "io/image_io.h"
#include "scene/shading_names.h"

#include <chrono>
#include <set>

namespace glint {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

CaseStatus status_of(const Comparison& c, bool golden_exists) {
    switch (c.code) {
    case DiffCode::pass:
        return CaseStatus::pass;
    case DiffCode::warn:
        return CaseStatus::warn;
    case DiffCode::fail:
        return CaseStatus::fail;
    case DiffCode::mismatch:
        return CaseStatus::mismatch;
    case DiffCode::unreadable:
        return golden_exists ? CaseStatus::unreadable : CaseStatus::missing_golden;
    default:
        return CaseStatus::missing_output;
    }
}

} // namespace

CaseResult case_header(const SuiteCase& c, const Scene& scene, double cost) {
    CaseResult r;
    r.index = c.index;
    r.name = c.name;
    r.scene = c.scene.generic_string();
    r.golden = c.golden.generic_string();
    r.shading = shading_name(scene.render.shading);
    r.width = scene.render.width;
    r.height = scene.render.height;
    r.cost = cost;
    r.policy = c.policy;
    return r;
}

void judge_case(CaseResult& r, const std::string& render_error) {
    const auto start = Clock::now();
    std::error_code ec;
    if (!r.actual) {
        r.comparison = no_comparison(r.name, r.golden, "", DiffCode::runtime, "no output: " + render_error);
        r.status = CaseStatus::missing_output;
    } else {
        CompareOptions o;
        o.policy = r.policy;
        o.threads = 1;  // one thread per case keeps a shard's other cores for other shards
        o.ssim = false; // no policy reads it, and it would cost more than the render
        // A passing case is shown by its render alone (suite_report.h), so the images and the
        // per-pixel error are kept only for a case that did not pass: it is compared again
        // (the same numbers; a failure costs twice, a pass once).
        r.comparison = compare_with_golden(r.name, r.golden, *r.actual, o);
        if (r.comparison.code != DiffCode::pass && r.comparison.metrics) {
            o.keep_images = true;
            r.comparison = compare_with_golden(r.name, r.golden, *r.actual, o);
        }
        r.comparison.actual_path = actual_file(r.name);
        if (r.comparison.code == DiffCode::unreadable && !fs::exists(r.golden, ec))
            r.comparison.reason =
                "no golden " + r.golden + " (look at " + actual_file(r.name) + "; glint check --update blesses it)";
        r.status = status_of(r.comparison, fs::exists(r.golden, ec));
    }
    r.compare_seconds = seconds_since(start);
    r.comparison.seconds = r.render_seconds + r.compare_seconds;
}

std::vector<CaseResult> run_cases(const Suite& suite, const std::vector<size_t>& selected,
                                  const std::vector<Scene>& scenes, const std::vector<double>& costs,
                                  Renderer& renderer, const SuiteRunOptions& options) {
    std::vector<CaseResult> out;
    for (size_t i : selected) {
        CaseResult r = case_header(suite.cases[i], scenes[i], costs[i]);
        const auto start = Clock::now();
        Result<Image8> image = renderer.render(scenes[i]);
        r.render_seconds = seconds_since(start);
        std::string error;
        if (image)
            r.actual = std::move(*image);
        else
            error = image.error().message;
        judge_case(r, error);
        out.push_back(std::move(r));
        if (options.progress) options.progress(out.size(), selected.size(), out.back().name);
    }
    return out;
}

std::vector<std::string> orphan_goldens(const Suite& suite) {
    std::set<fs::path> folders, used;
    for (const SuiteCase& c : suite.cases) {
        folders.insert(c.golden.parent_path());
        used.insert(c.golden);
    }
    std::set<std::string> orphans;
    std::error_code ec;
    for (const fs::path& folder : folders)
        for (auto it = fs::directory_iterator(folder.empty() ? fs::path(".") : folder, ec);
             !ec && it != fs::directory_iterator(); it.increment(ec)) {
            const fs::path p = folder / it->path().filename();
            if (it->is_regular_file(ec) && p.extension() == ".png" && !used.count(p))
                orphans.insert(p.generic_string());
        }
    return {orphans.begin(), orphans.end()};
}

} // namespace glint
