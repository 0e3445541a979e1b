// Error metrics between two float images of the same size: what `glint diff`, the accuracy tests
// and the speed-vs-accuracy sweeps report.
//
// Conventions (every statistic below follows them):
// - Values are compared as stored (linear, or whatever the file holds), on the 0-1 scale of the
//   image: an 8-bit PNG's 1 LSB is 1/255, a 16-bit PNG's is 1/65535.
// - The per-element difference is d = |expected - actual| in float. Only the first `channels`
//   channels take part (3: RGB, 4: RGBA); the others are ignored.
// - Excluded pixels (mask value 1) take no part in anything, not even in the pixel counts.
// - Non-finite values: a NaN or Inf that is bitwise equal in both images is a difference of 0
//   (the golden recorded the same value). Any other pair involving a NaN or Inf is a *non-finite
//   mismatch*: the pixel is counted in `nonfinite_pixels` and in every over-threshold count, and it
//   is left out of the mean, max, RMSE, PSNR (which would otherwise all read inf or NaN) and
//   SSIM (where it reads as 0). A diff policy must fail on any (diff_policy.h does).
// - "Exceeds T" means d > T * (1 + threshold_slack). The slack absorbs the float rounding of
//   8-bit values (k/255 is not exact in float), so a 1-LSB 8-bit difference does not exceed 1/255;
//   it is far below a 16-bit LSB at every T, and T = 0 stays exact.
// - Results do not depend on the thread count: every row is reduced on its own, then rows are
//   summed in order (bit-exact for any `threads`).
#pragma once

#include <glint/image.h>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace glint {

inline constexpr double threshold_slack = 1e-4;

// True when a difference d exceeds threshold t under the rule above.
inline bool exceeds(double d, double t) { return d > t * (1.0 + threshold_slack); }

struct MetricOptions {
    int channels = 4;                           // 3 (RGB) or 4 (RGBA) channels take part
    const std::vector<uint8_t>* mask = nullptr; // width*height, 1 = excluded; nullptr: none excluded
    int threads = 0;                            // 0: hardware concurrency; the result is the same for any
    bool ssim = true;                           // SSIM costs about as much as everything else together
    // Extra thresholds to count pixels over (Metrics::over_counts, same order). A pixel counts once
    // however many of its channels exceed.
    std::vector<double> count_thresholds;
};

// Statistics of one channel, or of all compared channels together (Metrics::overall).
struct ChannelStats {
    double mean_abs = 0.0;
    double max_abs = 0.0;
    double rmse = 0.0;
    // 10 log10(1 / MSE), peak 1.0. +infinity when MSE is 0 (identical): test with std::isinf.
    double psnr = std::numeric_limits<double>::infinity();
    // The worst element: first pixel in scan order (top row first) with d == max_abs; for
    // `overall`, also the lowest channel among equals. x = y = -1 when nothing was compared.
    int x = -1;
    int y = -1;
    int channel = -1;
    float expected = 0.0f;
    float actual = 0.0f;
};

struct Metrics {
    int width = 0;
    int height = 0;
    int channels = 4;
    uint64_t compared_pixels = 0;        // pixels not excluded by the mask
    std::array<ChannelStats, 4> channel; // R, G, B, A (channels >= `channels` stay zero)
    ChannelStats overall;
    // The worst pixel's full colour in both images (overall.x, overall.y).
    std::array<float, 4> worst_expected{};
    std::array<float, 4> worst_actual{};
    // Share of compared pixels (0-1) with any channel exceeding 1/255 and 8/255.
    double over_1_255 = 0.0;
    double over_8_255 = 0.0;
    // Pixel counts over MetricOptions::count_thresholds, in the same order.
    std::vector<uint64_t> over_counts;
    // Non-finite mismatches (see above) and the first one in scan order (-1, -1 if none).
    uint64_t nonfinite_pixels = 0;
    int nonfinite_x = -1;
    int nonfinite_y = -1;
    // Mean SSIM over luminance (see compute_ssim); 1 when identical. NaN when not computed.
    double ssim = std::numeric_limits<double>::quiet_NaN();
};

// Compares `actual` against `expected`. Requires equal sizes and a mask (if any) of
// width*height entries; the caller checks (the CLI reports a mismatch as its own exit code).
Metrics compute_metrics(const ImageF& expected, const ImageF& actual, const MetricOptions& options = {});

// Mean SSIM (Wang, Bovik, Sheikh, Simoncelli, "Image Quality Assessment: From Error Visibility to
// Structural Similarity", IEEE TIP 13(4), 2004) with the paper's constants: an 11x11 circular-
// symmetric Gaussian window with sigma 1.5 (normalised to sum 1), K1 = 0.01, K2 = 0.03, dynamic
// range L = 1. It is computed on luminance Y = 0.2126 R + 0.7152 G + 0.0722 B (Rec. 709 weights,
// on the stored values; non-finite values read as 0), over the windows that lie wholly inside the
// image (the paper's reference code, filter2 'valid'); images under 11 pixels on a side use the
// largest odd window that fits. A window whose centre pixel is excluded by the mask is left out
// of the mean. 1 when no window is left.
double compute_ssim(const ImageF& expected, const ImageF& actual, const std::vector<uint8_t>* mask = nullptr,
                    int threads = 0);

// The per-pixel error that thresholds and heat maps use: max over the compared channels of d.
// Excluded pixels read 0, non-finite mismatches +infinity.
std::vector<float> pixel_error(const ImageF& expected, const ImageF& actual, int channels,
                               const std::vector<uint8_t>* mask = nullptr, int threads = 0);

} // namespace glint
