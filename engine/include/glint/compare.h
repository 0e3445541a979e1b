// Comparing an image with a golden: the one API that `glint diff`, `glint render --reference`,
// `glint check` and the tests' EXPECT_IMAGE_MATCHES all use, so that a pair of images gets the
// same verdict, the same reason and the same exit code whichever of them looked at it.
//
//   glint::CompareOptions o;                       // idiff defaults: any difference fails
//   o.policy.fail.threshold = 1.0 / 255;
//   glint::Comparison c = glint::compare_with_golden("teapot", "golden/teapot.png", image, o);
//   if (c.code != glint::DiffCode::pass) std::puts(c.reason.c_str());
//
// The steps, in order, each with its own outcome (docs/diff.md):
//   read      an input that is missing or does not decode          -> unreadable (4)
//   size      width/height differ, or the channel layouts differ   -> mismatch (3)
//   mask      a mask of another size                               -> mismatch (3)
//   metrics   metrics/metrics.h on the compared channels
//   verdict   metrics/diff_policy.h's evaluate()                   -> pass/warn/fail (0/1/2)
// Nothing here throws or prints; every outcome is a value in Comparison.
#pragma once

#include <glint/diff_policy.h>
#include <glint/metrics.h>

#include <glint/image.h>
#include <glint/result.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace glint {

// What a file's header says about its channels, which read_image's RGBA cannot tell.
struct ChannelLayout {
    bool colour = true; // RGB (false: grey)
    bool alpha = false; // a real alpha channel (an alpha that is 1 everywhere counts as none)
};

// An image read for comparison, with its layout.
struct CompareImage {
    ImageF image;
    ChannelLayout layout;
};

// Reads a PNG or PFM and probes its layout. Errors name the file.
Result<CompareImage> read_compare_image(const std::filesystem::path& path);
// An image rendered in memory (glint's RGBA8, opaque): RGB, no alpha.
CompareImage compare_image(const Image8& image);
std::string layout_name(const ChannelLayout& layout); // "RGB", "grey+alpha", ...

// x0 <= x < x1, y0 <= y < y1, clamped to the image.
struct IgnoreRect {
    int x0, y0, x1, y1;
};

struct CompareOptions {
    DiffPolicy policy;
    const ImageF* mask = nullptr; // same size as the images; max(R,G,B) >= 0.5 excludes a pixel
    std::vector<IgnoreRect> ignore;
    int threads = 0;          // 0: all cores; results do not depend on it
    bool ssim = true;         // SSIM costs about as much as every other metric together
    bool keep_images = false; // keep both images and the per-pixel error for reports
};

struct Comparison {
    std::string name;
    std::string expected_path, actual_path; // for display
    DiffCode code = DiffCode::pass;
    std::string reason;             // one sentence: the verdict's reason, or why there is no verdict
    std::optional<Metrics> metrics; // absent when the pair could not be compared
    DiffVerdict verdict;
    double seconds = 0.0; // reading + comparing
    // With CompareOptions::keep_images, once both images were read and their sizes match:
    std::optional<ImageF> expected, actual;
    std::vector<float> error;  // metrics.h's pixel_error (0 where excluded)
    std::vector<uint8_t> mask; // width*height, 1 = excluded; empty when nothing is
    float scale_max = 0.0f;    // heat map scale (report/heatmap.h's auto_scale)
};

Comparison compare_images(const std::string& name, const CompareImage& expected, const CompareImage& actual,
                          const CompareOptions& options);
// Both images from files (either may be missing: unreadable).
Comparison compare_files(const std::string& name, const std::filesystem::path& expected,
                         const std::filesystem::path& actual, const CompareOptions& options);
// A rendered image against a golden file; actual_path is left empty.
Comparison compare_with_golden(const std::string& name, const std::filesystem::path& golden, const Image8& actual,
                               const CompareOptions& options);
// A comparison that never happened (a file missing from one side, a render that failed).
Comparison no_comparison(const std::string& name, const std::string& expected_path, const std::string& actual_path,
                         DiffCode code, std::string reason);

// The worst code of a run: the highest number (docs/diff.md: 73 > 70 > 65 > 64 > 4 > 3 > 2 > 1 > 0).
DiffCode worst_code(DiffCode a, DiffCode b);

} // namespace glint
