// Running a suite's cases in one process: one Renderer (one device, its pipeline cache, and
// lavapipe's compiled shaders) for every case, each scene loaded once.
#pragma once

#include "suite/suite_report.h"

#include <glint/renderer.h>

#include <functional>

namespace glint {

struct SuiteRunOptions {
    // Called after each case: cases done, cases in this run, the case's name.
    std::function<void(size_t, size_t, const std::string&)> progress;
};

// A case without its outcome yet: name, paths, size, cost and policy from the manifest.
CaseResult case_header(const SuiteCase& c, const Scene& scene, double cost);

// Compares r.actual (when present) with r.golden under r.policy, and sets r.comparison, r.status
// and r.compare_seconds. `render_error` is the reason when r.actual is absent.
void judge_case(CaseResult& r, const std::string& render_error);

// Renders and judges `selected` (indices into suite.cases, in suite order); `scenes` and `costs`
// are per suite case.
std::vector<CaseResult> run_cases(const Suite& suite, const std::vector<size_t>& selected,
                                  const std::vector<Scene>& scenes, const std::vector<double>& costs,
                                  Renderer& renderer, const SuiteRunOptions& options);

// PNG files in the folders of the suite's goldens that no case uses (reg-suit's "deleted"),
// sorted, as paths in the manifest's terms.
std::vector<std::string> orphan_goldens(const Suite& suite);

} // namespace glint
