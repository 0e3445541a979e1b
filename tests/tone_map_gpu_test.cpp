// The GLSL tone map operators (shaders/tone_map.glsl), run in a compute shader on the device,
// against the C++ double-precision twin (engine/model/tone_map.cpp) over seeded colours from
// near black to far above 1; and the C++ operators against what their definitions promise.
#include "compute_harness.h"
#include "model/tone_map.h"
#include "test_util.h"

#include <glint_spirv/tone_map_test_comp.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

using test::Rng;

double f(double v) { return double(float(v)); }

// Colours in every regime the operators have: the toe (min channel < 0.08), below the knee,
// above it, far above 1, greys, single saturated channels, and exact zeros.
std::vector<dvec3> seeded_colors(int n) {
    Rng rng(12);
    std::vector<dvec3> out = {dvec3(0),   dvec3(0.08),    dvec3(0.76 + 0.04), dvec3(1),
                              dvec3(1e4), dvec3(5, 0, 0), dvec3(0, 0.8, 0),   dvec3(0.2, 0.5, 90)};
    for (int i = 0; i < n; ++i) {
        const double scale[] = {0.1, 1.0, 4.0, 100.0};
        double s = scale[rng.next() % 4];
        dvec3 c(rng.uniform(0, s), rng.uniform(0, s), rng.uniform(0, s));
        switch (rng.next() % 4) {
        case 0:
            c = dvec3(c.x);
            break; // grey
        case 1:
            c.y = c.z = 0;
            break; // one channel
        default:
            break;
        }
        out.push_back(dvec3(f(c.x), f(c.y), f(c.z)));
    }
    return out;
}

TEST(ToneMapGpu, GlslMatchesCppTwinForEveryOperator) {
    const std::vector<dvec3> colors = seeded_colors(4000);
    const ToneMap ops[] = {ToneMap::none, ToneMap::khr_pbr_neutral, ToneMap::aces};
    std::vector<gpu::vec4> inputs;
    for (ToneMap op : ops)
        for (dvec3 c : colors) inputs.push_back(gpu::vec4(float(c.x), float(c.y), float(c.z), float(op)));
    auto got = test::run_compute(tone_map_test_comp_spv, tone_map_test_comp_spv_size, inputs.data(),
                                 inputs.size() * sizeof(gpu::vec4), uint32_t(inputs.size()));
    ASSERT_EQ(got.size(), inputs.size());
    for (size_t o = 0; o < 3; ++o) {
        double worst = 0;
        for (size_t i = 0; i < colors.size(); ++i) {
            const size_t k = o * colors.size() + i;
            const dvec3 ref = tone_map(colors[i], ops[o]);
            for (int ch = 0; ch < 3; ++ch) {
                // Relative above 1 (the identity passes 1e4 through), absolute below.
                double e = std::abs(double(got[k][ch]) - ref[ch]) / std::max(1.0, std::abs(ref[ch]));
                if (!std::isfinite(double(got[k][ch]))) e = INFINITY;
                worst = std::max(worst, e);
                ASSERT_LE(e, 1e-5) << tone_map_name(ops[o]) << " of (" << colors[i].x << ", " << colors[i].y << ", "
                                   << colors[i].z << ") channel " << ch << ": gpu " << got[k][ch] << ", c++ "
                                   << ref[ch];
            }
        }
        std::printf("  %s: %zu colours, worst %.2e\n", tone_map_name(ops[o]), colors.size(), worst);
    }
}

TEST(ToneMap, NeutralIsTheIdentityLessTheOffsetBelowTheKnee) {
    // min channel >= 0.08: offset 0.04; peak after the offset < 0.76: no compression.
    dvec3 c = tone_map_khr_pbr_neutral(dvec3(0.5, 0.3, 0.2));
    EXPECT_NEAR(c.r, 0.46, 1e-15);
    EXPECT_NEAR(c.g, 0.26, 1e-15);
    EXPECT_NEAR(c.b, 0.16, 1e-15);
    // The toe: x - 6.25 x^2 off every channel, 0 for black.
    EXPECT_EQ(tone_map_khr_pbr_neutral(dvec3(0)), dvec3(0));
    dvec3 toe = tone_map_khr_pbr_neutral(dvec3(0.04, 0.5, 0.5));
    EXPECT_NEAR(toe.r, 0.04 - (0.04 - 6.25 * 0.04 * 0.04), 1e-15);
}

TEST(ToneMap, NeutralRollsPeaksOffBelowOneAndDesaturatesThem) {
    double last = 0;
    for (double v : {0.81, 1.0, 2.0, 10.0, 1e3, 1e6}) {
        dvec3 g = tone_map_khr_pbr_neutral(dvec3(v));
        EXPECT_LT(g.r, 1.0) << v;
        EXPECT_GT(g.r, last) << v; // monotone
        EXPECT_DOUBLE_EQ(g.r, g.g);
        last = g.r;
    }
    EXPECT_GT(last, 0.9999);
    // Continuous at the knee (peak 0.76 after the offset): both sides within float noise.
    dvec3 below = tone_map_khr_pbr_neutral(dvec3(0.8 - 1e-9)), above = tone_map_khr_pbr_neutral(dvec3(0.8 + 1e-9));
    EXPECT_NEAR(below.r, above.r, 1e-8);
    // A bright pure red keeps red as its peak but gains green and blue (towards white).
    dvec3 red = tone_map_khr_pbr_neutral(dvec3(5, 0, 0));
    EXPECT_LT(red.r, 1.0);
    EXPECT_GT(red.g, 0.2);
    EXPECT_DOUBLE_EQ(red.g, red.b);
    EXPECT_GT(red.r, red.g);
}

TEST(ToneMap, AcesMapsGreysMonotonicallyIntoZeroToOne) {
    double last = -1;
    for (double v : {0.0, 0.01, 0.18, 0.5, 1.0, 4.0, 16.0, 1e3}) {
        dvec3 g = tone_map_aces(dvec3(v));
        EXPECT_GE(g.r, 0.0) << v;
        EXPECT_LE(g.r, 1.0) << v;
        EXPECT_GE(g.r, last) << v;
        last = g.r;
    }
    // The fit tends to 1/0.983729 > 1 and the output matrix keeps greys grey: clamped to 1.
    EXPECT_EQ(tone_map_aces(dvec3(1e6)), dvec3(1.0));
    // Filmic: mid-grey comes out darker than it went in, 1 comes out below 1.
    EXPECT_LT(tone_map_aces(dvec3(0.18)).g, 0.18);
    EXPECT_LT(tone_map_aces(dvec3(1.0)).g, 1.0);
}

TEST(ToneMap, DisplayColorAppliesExposureThenToneMapThenClamp) {
    RenderSettings r;
    const dvec3 c(0.3, 1.7, 0.02);
    EXPECT_EQ(display_color(c, r), dvec3(0.3, 1.0, 0.02)); // the defaults: the clamp, bit for bit
    r.exposure = 1;
    EXPECT_EQ(display_color(c, r), dvec3(0.6, 1.0, 0.04));
    r.tone_map = ToneMap::khr_pbr_neutral;
    EXPECT_EQ(display_color(c, r), glm::clamp(tone_map_khr_pbr_neutral(2.0 * c), dvec3(0), dvec3(1)));
    r.exposure = -2;
    r.tone_map = ToneMap::aces;
    EXPECT_EQ(display_color(c, r), tone_map_aces(0.25 * c));
    EXPECT_EQ(exposure_scale(0), 1.0f);
    EXPECT_EQ(exposure_scale(-3), 0.125f);
}

TEST(ToneMap, NamesRoundTripThroughTheOneTable) {
    for (const auto& [name, op] : tone_map_names) EXPECT_STREQ(tone_map_name(op), name);
    EXPECT_STREQ(tone_map_name(ToneMap::khr_pbr_neutral), "khr-pbr-neutral");
}

} // namespace
} // namespace glint
