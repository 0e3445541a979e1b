// The results of a suite run (whole, one shard, or shards merged) and the three files it leaves:
// report.json, junit.xml and report.html (schema and page in docs/diff.md, "Suites").
//
// Determinism: the same cases with the same images give the same bytes in all three, apart from
// timings, which are kept where a comparison can strip them: JSON keys named "seconds", JUnit
// `time="..."` attributes and HTML <span class="t">...</span>. A merged report is therefore
// byte-identical to the unsharded one once those are stripped (tests/check_cli_test.cpp).
#pragma once

#include "suite/manifest.h"
#include "suite/shard.h"

#include <glint/compare.h>
#include <glint/image.h>
#include <glint/result.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace glint {

// A case's outcome beyond its exit code: what the report shows as the row's label.
enum class CaseStatus { pass, warn, fail, mismatch, missing_golden, unreadable, missing_output };
const char* case_status_name(CaseStatus status); // "pass", ..., "missing-golden", "missing-output"

struct CaseResult {
    size_t index = 0; // in the whole suite
    std::string name;
    std::string scene, golden, shading; // as the manifest resolved them
    int width = 0, height = 0;
    double cost = 0; // shard.h's estimate
    DiffPolicy policy;
    CaseStatus status = CaseStatus::pass;
    Comparison comparison;           // its actual_path is the actual image relative to the report's folder
    std::optional<Image8> actual;    // the render (absent: missing output)
    std::vector<uint8_t> actual_png; // its PNG bytes once encoded (encode_actuals), else empty
    double render_seconds = 0, compare_seconds = 0;
};

struct SuiteReport {
    std::string suite;
    std::string manifest;
    size_t suite_size = 0;            // cases in the whole suite
    std::optional<ShardSpec> shard;   // absent: the whole suite (also after a merge)
    std::vector<CaseResult> cases;    // by index
    std::vector<std::string> orphans; // goldens beside the suite's goldens that no case uses
    DiffCode exit_code = DiffCode::pass;
};

// The actual image's path inside a report folder: actual/<name>.png.
std::string actual_file(const std::string& case_name);

// The highest case code (docs/diff.md's order).
DiffCode suite_exit_code(const std::vector<CaseResult>& cases);

// Encodes every case's render as PNG once (CaseResult::actual_png), for actual/<case>.png and
// the HTML page alike.
Status encode_actuals(SuiteReport& report);

std::string suite_json(const SuiteReport& report);
std::string suite_junit(const SuiteReport& report);
// Cases that did not pass show expected | actual | heat map and the slider (their comparison
// kept its images); a passing case, or one without a golden or of another size, shows its render
// alone (CaseResult::actual).
Result<std::string> suite_html(const SuiteReport& report);

// Reads a report.json written by suite_json, with the actual images it names from `folder`, and
// compares them again with their goldens (the merge's inputs). Errors name the file and field.
Result<SuiteReport> read_suite_report(const std::filesystem::path& folder);

// Merges shard reports: they must come from one suite (same name, manifest and size), be shards
// of one N, each K once, and together hold every case once. The result is a whole-suite report.
Result<SuiteReport> merge_reports(std::vector<SuiteReport> shards);

} // namespace glint
