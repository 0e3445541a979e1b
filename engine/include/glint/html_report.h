// One self-contained HTML page per `glint diff` or `glint check` run: every comparison with its verdict, metrics,
// the expected, actual and diff images, and a slider view (actual over expected, clipped at the
// slider). Images are embedded as base64 PNG data: URIs; the page loads nothing else, so it can be
// archived as one CI artefact and opened offline.
//
// Page contract (tests/html_report_browser_test.cpp relies on it):
// - one <section class="comparison"> per entry, failures first (unreadable, mismatch, fail, warn,
//   pass; then by name), with data-name and data-verdict attributes;
// - a section with only one image (no golden yet; sizes that differ) shows it alone, no slider;
// - in each section with both images, <input type="range" class="slider"> (0-100, initial 50) sets the
//   share of the width, from the left, where the actual image is shown over the expected one
//   (CSS clip-path on img.over);
// - opening the page with the fragment #selftest runs a page-side check that moves every slider
//   and writes one line per section into <pre id="selftest">: name, verdict, and which image is
//   visible at 30% of the width with the slider at 50 and at 10 ("over" then "under" when the
//   slider works); then "filter STATUS visible=N" after showing only that status (for each status
//   present, in page order), "search NAME visible=N" after typing the first section's name in the
//   search box, "thumbs shown=N of M" and "images decoded=N of M" (images with a decoded size);
// - a filter bar: one checkbox.filter per status present (value = the status) and
//   input#search (a substring of the name); unchecked or unmatched sections and summary rows are
//   hidden (display none);
// - the summary table has one row per entry with a thumbnail (img.thumb, its source copied from
//   the section's actual image, or expected, by the page script so the bytes are not repeated);
// - timings are inside <span class="t">, and only there, so two reports can be compared with
//   them stripped.
#pragma once

#include <glint/diff_policy.h>
#include <glint/metrics.h>

#include <glint/result.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace glint {

struct ReportEntry {
    std::string name;          // what the comparison is called (a relative file name)
    std::string expected_path; // as given, for display
    std::string actual_path;
    DiffCode code = DiffCode::pass;
    std::string reason;             // the verdict's sentence, or the error
    std::optional<Metrics> metrics; // absent when the pair could not be compared
    // Encoded PNG files (png_bytes), empty when not available. diff_png is the bare heat map
    // (same size as the images, so the three line up); the page draws its scale bar for scale_max.
    std::vector<uint8_t> expected_png, actual_png, diff_png;
    float scale_max = 0.0f;
    int width = 0, height = 0;
    std::string status;             // the label when it says more than the verdict ("MISSING-GOLDEN"); "": the verdict
    std::vector<std::string> facts; // extra lines shown as text (the thresholds used, the scene, ...)
    std::string timing;             // shown inside <span class="t"> (see the page contract)
};

// The whole page. `title` names the run (e.g. the two inputs).
std::string html_report(std::vector<ReportEntry> entries, const std::string& title);

// RFC 4648 base64 with padding.
std::string base64(const uint8_t* data, size_t size);

// Encodes an 8-bit image as PNG bytes (io/image_io's encode_png, compression level 6).
Result<std::vector<uint8_t>> png_bytes(const Image8& image);

} // namespace glint
