// Metrics on images whose answers are known by hand, the non-finite rules, the diff policy's
// allowance rule, and that the result does not depend on the thread count.
#include "metrics/diff_policy.h"
#include "metrics/metrics.h"
#include "report/heatmap.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace glint {
namespace {

ImageF constant(int w, int h, float v) {
    ImageF image(w, h);
    for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = (i % 4 == 3) ? 1.0f : v;
    return image;
}

TEST(Metrics, IdenticalImagesHaveZeroErrorInfinitePsnrAndSsimOne) {
    const ImageF a = constant(16, 16, 0.3f);
    const Metrics m = compute_metrics(a, a);
    EXPECT_EQ(m.compared_pixels, 256u);
    EXPECT_EQ(m.overall.mean_abs, 0.0);
    EXPECT_EQ(m.overall.max_abs, 0.0);
    EXPECT_EQ(m.overall.rmse, 0.0);
    EXPECT_TRUE(std::isinf(m.overall.psnr) && m.overall.psnr > 0);
    for (int c = 0; c < 4; ++c) EXPECT_TRUE(std::isinf(m.channel[size_t(c)].psnr));
    EXPECT_DOUBLE_EQ(m.ssim, 1.0);
    EXPECT_EQ(m.over_1_255, 0.0);
    EXPECT_EQ(m.nonfinite_pixels, 0u);
}

// 4x4 RGB, one green value off by exactly 0.5 (0.25 -> 0.75, both exact in float):
// per channel over 16 pixels, overall over 48 elements.
TEST(Metrics, SinglePixelOffByHalfGivesHandComputedValues) {
    const ImageF a = constant(4, 4, 0.25f);
    ImageF b = a;
    b.at(2, 1)[1] = 0.75f;
    MetricOptions o;
    o.channels = 3;
    const Metrics m = compute_metrics(a, b, o);
    EXPECT_EQ(m.compared_pixels, 16u);
    EXPECT_DOUBLE_EQ(m.channel[1].mean_abs, 0.5 / 16);
    EXPECT_DOUBLE_EQ(m.channel[1].max_abs, 0.5);
    EXPECT_DOUBLE_EQ(m.channel[1].rmse, std::sqrt(0.25 / 16));    // 0.125
    EXPECT_NEAR(m.channel[1].psnr, 10 * std::log10(64.0), 1e-12); // 18.0618 dB
    EXPECT_EQ(m.channel[0].max_abs, 0.0);
    EXPECT_TRUE(std::isinf(m.channel[0].psnr));
    EXPECT_DOUBLE_EQ(m.overall.mean_abs, 0.5 / 48);
    EXPECT_DOUBLE_EQ(m.overall.rmse, std::sqrt(0.25 / 48));
    EXPECT_NEAR(m.overall.psnr, 10 * std::log10(192.0), 1e-12); // 22.833 dB
    EXPECT_DOUBLE_EQ(m.overall.max_abs, 0.5);
    EXPECT_EQ(m.overall.x, 2);
    EXPECT_EQ(m.overall.y, 1);
    EXPECT_EQ(m.overall.channel, 1);
    EXPECT_EQ(m.overall.expected, 0.25f);
    EXPECT_EQ(m.overall.actual, 0.75f);
    EXPECT_EQ(m.worst_expected[1], 0.25f);
    EXPECT_EQ(m.worst_actual[1], 0.75f);
    EXPECT_EQ(m.worst_actual[0], 0.25f);
    EXPECT_DOUBLE_EQ(m.over_1_255, 1.0 / 16);
    EXPECT_DOUBLE_EQ(m.over_8_255, 1.0 / 16);
    EXPECT_LT(m.ssim, 1.0);
}

TEST(Metrics, MaskExcludesThePixel) {
    const ImageF a = constant(4, 4, 0.25f);
    ImageF b = a;
    b.at(2, 1)[1] = 0.75f;
    std::vector<uint8_t> mask(16, 0);
    mask[1 * 4 + 2] = 1;
    MetricOptions o;
    o.channels = 3;
    o.mask = &mask;
    const Metrics m = compute_metrics(a, b, o);
    EXPECT_EQ(m.compared_pixels, 15u);
    EXPECT_EQ(m.overall.max_abs, 0.0);
    EXPECT_TRUE(std::isinf(m.overall.psnr));
    EXPECT_EQ(m.over_1_255, 0.0);
    EXPECT_EQ(m.overall.x, 0) << "worst pixel is the first compared one when all are equal";
}

TEST(Metrics, OneLsbOf8BitDoesNotExceedOneOver255) {
    ImageF a = constant(2, 1, 0.0f), b = a;
    a.at(0, 0)[0] = 254.0f / 255.0f;
    b.at(0, 0)[0] = 255.0f / 255.0f;
    a.at(1, 0)[2] = 2.0f / 255.0f;
    b.at(1, 0)[2] = 0.0f;
    const Metrics m = compute_metrics(a, b);
    EXPECT_EQ(m.over_1_255, 0.5) << "1 LSB is not over 1/255, 2 LSB are";
    EXPECT_TRUE(exceeds(2.0 / 65535.0, 1.0 / 65535.0));
    EXPECT_FALSE(exceeds(0.0, 0.0));
    EXPECT_TRUE(exceeds(1e-9, 0.0)) << "threshold 0 is exact";
}

TEST(Metrics, BitwiseEqualNanAndInfAreNoDifferenceOthersAreMismatches) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    ImageF a = constant(4, 1, 0.5f), b = a;
    a.at(0, 0)[0] = b.at(0, 0)[0] = nan; // same NaN: fine
    a.at(1, 0)[1] = b.at(1, 0)[1] = inf; // same Inf: fine
    const Metrics same = compute_metrics(a, b);
    EXPECT_EQ(same.nonfinite_pixels, 0u);
    EXPECT_EQ(same.overall.max_abs, 0.0);

    b.at(2, 0)[2] = nan;  // NaN vs 0.5
    b.at(3, 0)[0] = -inf; // -Inf vs 0.5
    const Metrics m = compute_metrics(a, b);
    EXPECT_EQ(m.nonfinite_pixels, 2u);
    EXPECT_EQ(m.nonfinite_x, 2);
    EXPECT_EQ(m.nonfinite_y, 0);
    EXPECT_EQ(m.overall.max_abs, 0.0) << "mismatches stay out of the numeric statistics";
    EXPECT_EQ(m.over_8_255, 0.5) << "but count as over every threshold";
    EXPECT_TRUE(std::isfinite(m.ssim));
}

TEST(Metrics, SsimOfOnePixelMatchesTheFormula) {
    // A 1x1 image has a 1x1 window: SSIM = (2xy + C1) / (x^2 + y^2 + C1) (the contrast term is C2/C2).
    const ImageF a = constant(1, 1, 0.5f), b = constant(1, 1, 0.25f);
    const double c1 = 1e-4;
    EXPECT_NEAR(compute_ssim(a, b), (2 * 0.5 * 0.25 + c1) / (0.25 + 0.0625 + c1), 1e-5);
}

TEST(Metrics, SsimFallsWithNoiseAndIgnoresAConstantImagesPair) {
    test::Rng rng(7);
    ImageF a(64, 48);
    for (float& v : a.rgba) v = float(rng.uniform());
    ImageF slight = a, heavy = a;
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        slight.rgba[i] += float(rng.uniform(-0.02, 0.02));
        heavy.rgba[i] = float(rng.uniform());
    }
    const double s1 = compute_ssim(a, slight), s2 = compute_ssim(a, heavy);
    EXPECT_GT(s1, 0.9);
    EXPECT_LT(s2, 0.2);
    EXPECT_GT(s1, s2);
}

TEST(Metrics, ResultsAreBitExactForAnyThreadCount) {
    test::Rng rng(3);
    ImageF a(257, 131), b(257, 131);
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        a.rgba[i] = float(rng.uniform());
        b.rgba[i] = a.rgba[i] + float(rng.uniform(-0.05, 0.05));
    }
    b.at(100, 50)[0] = std::numeric_limits<float>::quiet_NaN(); // one row takes the exact path
    std::vector<uint8_t> mask(size_t(257) * 131, 0);
    for (size_t i = 0; i < mask.size(); i += 7) mask[i] = 1;
    MetricOptions o;
    o.mask = &mask;
    o.count_thresholds = {0.01, 0.03};
    o.threads = 1;
    const Metrics ref = compute_metrics(a, b, o);
    for (int t : {2, 3, 8, 64}) {
        o.threads = t;
        const Metrics m = compute_metrics(a, b, o);
        for (int c = 0; c < 4; ++c) {
            EXPECT_EQ(m.channel[size_t(c)].mean_abs, ref.channel[size_t(c)].mean_abs) << t;
            EXPECT_EQ(m.channel[size_t(c)].rmse, ref.channel[size_t(c)].rmse) << t;
            EXPECT_EQ(m.channel[size_t(c)].max_abs, ref.channel[size_t(c)].max_abs) << t;
            EXPECT_EQ(m.channel[size_t(c)].x, ref.channel[size_t(c)].x) << t;
        }
        EXPECT_EQ(m.overall.mean_abs, ref.overall.mean_abs) << t;
        EXPECT_EQ(m.overall.psnr, ref.overall.psnr) << t;
        EXPECT_EQ(m.ssim, ref.ssim) << t;
        EXPECT_EQ(m.over_counts, ref.over_counts) << t;
        EXPECT_EQ(m.nonfinite_pixels, ref.nonfinite_pixels) << t;
    }
}

Metrics with_counts(uint64_t compared, uint64_t over_fail, uint64_t over_hard) {
    Metrics m;
    m.compared_pixels = compared;
    m.over_counts = {over_fail, over_hard, 0, 0};
    return m;
}

TEST(DiffPolicy, LargerOfPercentAndPixelAllowanceWins) {
    DiffPolicy p;
    p.fail.percent = 1.0; // 1% of 1000 = 10 pixels
    p.fail.allowed_pixels = 20;
    EXPECT_EQ(evaluate(p, with_counts(1000, 20, 0)).code, DiffCode::pass);
    EXPECT_EQ(evaluate(p, with_counts(1000, 21, 0)).code, DiffCode::fail);
    p.fail.allowed_pixels = 5;
    EXPECT_EQ(evaluate(p, with_counts(1000, 10, 0)).code, DiffCode::pass);
    EXPECT_EQ(evaluate(p, with_counts(1000, 11, 0)).code, DiffCode::fail);
    EXPECT_EQ(evaluate(p, with_counts(1000, 1, 1)).code, DiffCode::fail) << "hard limit ignores allowances";
}

TEST(Heatmap, ViridisEndsAtThePublishedColours) {
    EXPECT_EQ(viridis(0.0f), (std::array<uint8_t, 3>{0x44, 0x01, 0x54}));
    EXPECT_EQ(viridis(0.5f), (std::array<uint8_t, 3>{0x21, 0x90, 0x8C}));
    EXPECT_EQ(viridis(1.0f), (std::array<uint8_t, 3>{0xFD, 0xE7, 0x25}));
    EXPECT_EQ(viridis(std::numeric_limits<float>::quiet_NaN()), viridis(0.0f));
    EXPECT_EQ(viridis(7.0f), viridis(1.0f));
}

} // namespace
} // namespace glint
