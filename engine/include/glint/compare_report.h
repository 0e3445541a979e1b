// The files a comparison run leaves for CI: JSON for scripts, JUnit XML for the CI's test view,
// and an HTML page for a person (report/html_report.h draws it; report_entry() feeds it). Every
// writer is deterministic: the same comparisons give the same bytes, timings aside.
#pragma once

#include <glint/compare.h>

#include <glint/html_report.h>

#include <string>
#include <vector>

namespace glint {

// `glint diff --json`'s document (schema in docs/diff.md): exit code, verdict, policy, one entry
// per comparison with its metrics. Indented by 2, ends with a newline.
std::string diff_json(const std::vector<Comparison>& comparisons, const DiffPolicy& policy, DiffCode exit_code);

// JUnit XML as Jenkins, GitLab and GitHub reporters read it: fail, mismatch and missing files are
// <failure>; unreadable inputs and errors are <error>; a warning passes with the reason in
// <system-out>. `suite` names the <testsuite>, `classname` every <testcase>; `details[i]` (may be
// shorter than the comparisons) is added to the i-th case's failure text.
std::string junit_xml(const std::vector<Comparison>& comparisons, const std::string& suite,
                      const std::string& classname, const std::vector<std::string>& details = {});

// The HTML entry of a comparison: verdict, metrics, and (when it kept its images) the expected,
// actual and heat-map PNGs. Fails only when a PNG cannot be encoded.
Result<ReportEntry> report_entry(const Comparison& comparison);

} // namespace glint
