// Stability under motion (accuracy/motion.h, accuracy/stability_metrics.h, glint motion): the
// metrics on images whose answer is known by construction, then the lecture's failure scenes at
// two tessellation levels each, 128x128 and 16 frames (docs/motion.md has the 60-frame numbers).
// The scene thresholds come from the geometry of each scene (worked out in the comments), not from
// a run; each can fail: a Gouraud that tracked the highlight, or a flat shading that did not flash,
// would fail them.
#include "accuracy/motion.h"
#include "accuracy/motion_study.h"
#include "accuracy/stability_metrics.h"
#include "io/scene_json.h"
#include "test_util.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace glint {
namespace {

constexpr int kSize = 16;

// A grey image with a bright 3x3 square centred at (cx, cy) (pixel indices).
ImageF square(double cx, double cy, float grey = 0.2f, float bright = 0.9f) {
    ImageF img(kSize, kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            bool in = std::abs(x - cx) <= 1 && std::abs(y - cy) <= 1;
            float v = in ? bright : grey;
            float* p = img.at(x, y);
            p[0] = p[1] = p[2] = v, p[3] = 1;
        }
    return img;
}

TruthFrame truth_of(const ImageF& img) {
    TruthFrame t;
    t.width = img.width, t.height = img.height;
    for (int i = 0; i < img.width * img.height; ++i) {
        const float* p = &img.rgba[size_t(i) * 4];
        t.luminance.push_back(0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]);
        t.interior.push_back(1);
    }
    return t;
}

const dvec3 kNoBackground{1, 0, 1}; // a colour no test image uses

TEST(StabilityMetrics, MethodEqualToTruthScoresZeroOnEveryMetric) {
    StabilityMeter m(kNoBackground);
    for (int k = 0; k < 5; ++k) m.add(square(4 + k, 8), truth_of(square(4 + k, 8)));
    StabilitySummary s = m.summary();
    EXPECT_EQ(s.frames, 5);
    EXPECT_EQ(s.flicker_max, 0);
    EXPECT_EQ(s.position_max, 0);
    EXPECT_EQ(s.step_max, 0);
    EXPECT_EQ(s.edge_offset_max, 0);
    EXPECT_EQ(s.crawl_max, 0);
    EXPECT_EQ(s.flash_max, 0);
    EXPECT_EQ(s.highlight_frames, 5);
    EXPECT_EQ(s.edge_frames, 5);
    EXPECT_NEAR(m.frames()[2].x, 6.5, 1e-9); // pixel centres at x + 0.5
}

TEST(StabilityMetrics, HighlightThatLagsEveryOtherFrameJittersByItsLag) {
    // The truth's square moves 1 px a frame; the method's is 2 px behind on odd frames.
    StabilityMeter m(kNoBackground);
    for (int k = 0; k < 6; ++k) m.add(square(4 + k - (k % 2 ? 2 : 0), 8), truth_of(square(4 + k, 8)));
    StabilitySummary s = m.summary();
    EXPECT_NEAR(s.position_max, 2.0, 1e-9);
    EXPECT_NEAR(s.position_rms, std::sqrt(2.0), 1e-9); // 0, 2, 0, 2, 0, 2
    EXPECT_NEAR(s.step_max, 2.0, 1e-9);                // every step is 2 px off the truth's
    EXPECT_NEAR(s.step_rms, 2.0, 1e-9);
    EXPECT_EQ(s.flicker_max, 0); // the peak never changes
    // Lagging 2 px, 6 of each 3x3 square's pixels lie outside the other (xor 12); the truth's edge is 8 px.
    EXPECT_NEAR(s.edge_offset_max, 12.0 / 8.0, 1e-9);
}

TEST(StabilityMetrics, FlashCountsOnlyJumpsBeyondTheTruthsOwn) {
    // Still truth; the method's square dims by 0.3 at frame 2 and comes back at frame 3.
    StabilityMeter m(kNoBackground);
    ImageF truth = square(8, 8);
    for (int k = 0; k < 4; ++k) m.add(k == 2 ? square(8, 8, 0.2f, 0.6f) : truth, truth_of(truth));
    EXPECT_NEAR(m.frames()[2].flash, 0.3 * 255, 1e-3);
    EXPECT_NEAR(m.frames()[3].flash, 0.3 * 255, 1e-3);
    EXPECT_NEAR(m.frames()[1].flash, 0, 1e-9);
    EXPECT_NEAR(m.frames()[2].flash_area, 100.0 * 9 / (kSize * kSize), 1e-9); // the 3x3 square
    EXPECT_NEAR(m.summary().peak_swing, 0.3 * 255, 1e-3);
    EXPECT_NEAR(m.summary().flicker_max, 0.3 * 255, 1e-3);
    // A method that stays still while the truth changes is not flashing.
    StabilityMeter still(kNoBackground);
    for (int k = 0; k < 3; ++k) still.add(truth, truth_of(square(8, 8, 0.2f, 0.9f - 0.2f * float(k))));
    EXPECT_EQ(still.summary().flash_max, 0);
}

TEST(StabilityMetrics, PixelsTheMethodLeavesAtTheBackgroundAreOutsideTheDomain) {
    ImageF truth = square(8, 8), method = truth;
    for (int x = 0; x < kSize; ++x) { // the method misses the top row: background colour
        float* p = method.at(x, 0);
        p[0] = 1, p[1] = 0, p[2] = 1;
    }
    StabilityMeter m(kNoBackground);
    m.add(method, truth_of(truth));
    EXPECT_NEAR(m.frames()[0].mean_error, 0, 1e-9);
}

// --- paths ---

Scene one_light_one_sphere() {
    Scene s;
    s.materials.push_back({});
    Object o;
    o.shape = SphereShape{};
    o.transform = glm::translate(dmat4(1.0), dvec3(2, 0, 0));
    s.objects.push_back(o);
    Light l;
    l.position = {0, 1, 0};
    s.lights.push_back(l);
    return s;
}

TEST(MotionPath, LightMovesLinearlyFromFirstToLastFrame) {
    Scene s = one_light_one_sphere();
    MotionPath p;
    p.from = {-1, 1, 0}, p.to = {1, 3, 0}, p.frames = 5;
    ASSERT_TRUE(check_motion(s, p).ok());
    EXPECT_EQ(scene_at_frame(s, p, 0).lights[0].position, dvec3(-1, 1, 0));
    EXPECT_EQ(scene_at_frame(s, p, 2).lights[0].position, dvec3(0, 2, 0));
    EXPECT_EQ(scene_at_frame(s, p, 4).lights[0].position, dvec3(1, 3, 0));
}

TEST(MotionPath, ObjectTurnsAboutItsOwnOriginAndIsTranslated) {
    Scene s = one_light_one_sphere();
    MotionPath p;
    p.target = MotionPath::Target::object;
    p.spin_deg = 90, p.to = {0, 0, 4}, p.frames = 3;
    ASSERT_TRUE(check_motion(s, p).ok());
    dmat4 m = scene_at_frame(s, p, 2).objects[0].transform;
    dvec3 origin = dvec3(m * glm::dvec4(0, 0, 0, 1)), x_axis = dvec3(m * glm::dvec4(1, 0, 0, 1)) - origin;
    EXPECT_NEAR(glm::length(origin - dvec3(2, 0, 4)), 0, 1e-12);  // translated, not swung about the world origin
    EXPECT_NEAR(glm::length(x_axis - dvec3(0, 0, -1)), 0, 1e-12); // +X turned 90 deg about +Y
}

TEST(MotionPath, RejectsMissingTargetsTooFewFramesAndStillObjects) {
    Scene s = one_light_one_sphere();
    MotionPath p;
    p.index = 1;
    EXPECT_NE(check_motion(s, p).error().message.find("--move light:1"), std::string::npos);
    p.index = 0, p.frames = 1;
    EXPECT_NE(check_motion(s, p).error().message.find("--frames"), std::string::npos);
    p.frames = 4, p.target = MotionPath::Target::object;
    EXPECT_NE(check_motion(s, p).error().message.find("nothing moves"), std::string::npos);
    p.spin_deg = 10, p.axis = {0, 0, 0};
    EXPECT_NE(check_motion(s, p).error().message.find("--axis"), std::string::npos);
}

// --- the lecture's failure scenes ---

Scene lecture(const char* name) {
    auto loaded = load_scene(test::source_path(std::string("scenes/lecture/") + name));
    EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
    Scene s = loaded.ok() ? *loaded : Scene{};
    s.render.width = s.render.height = 128;
    return s;
}

// Runs `shadings` x `levels` (in that nesting: level-major) and returns one summary each.
std::vector<StabilitySummary> study(const Scene& scene, const MotionPath& path, std::vector<Shading> shadings,
                                    std::vector<int> levels) {
    auto r = test::make_renderer();
    if (!r) return {};
    MotionOptions o;
    o.configs.clear();
    o.strip_frames = 0;
    for (int level : levels)
        for (Shading s : shadings) o.configs.push_back({s, level, 0});
    auto result = run_motion_study(*r, scene, path, o);
    EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
    EXPECT_EQ(r->validation_messages(), 0u);
    std::vector<StabilitySummary> out;
    if (!result.ok()) return out;
    for (const StabilityMeter& m : result->meters) out.push_back(m.summary());
    for (size_t i = 0; i < out.size(); ++i)
        std::printf("  %-8s L%-3d flicker rms %6.2f max %6.2f swing %6.2f  pos rms %6.2f  step rms %6.2f  edge %5.2f"
                    "  crawl %5.2f  flash max %6.2f\n",
                    shading_name(o.configs[i].shading), o.configs[i].tessellation, out[i].flicker_rms,
                    out[i].flicker_max, out[i].peak_swing, out[i].position_rms, out[i].step_rms,
                    out[i].edge_offset_mean, out[i].crawl_rms, out[i].flash_max);
    return out;
}

// gouraud_missed_highlight: a point light 0.8 above a 4x4 plane moves 2 units along x in 16
// frames (0.13 units a frame). Shininess 60 puts the specular lobe's half-maximum at ~8.6 deg, a
// highlight ~0.2 units across, ~180/255 above the diffuse level (the truth's peak is ~247/255).
// Level 16 spaces vertices 0.5 apart: Gouraud's peak is the brightest vertex, and it rises by
// most of the 180 when the highlight reaches a vertex and falls back between vertices, within a
// frame or two: pops of > 50/255 and an RMS flicker > 20/255, and a swing of its peak against the
// truth's of > 100/255 (some frame puts no vertex in the lobe, some one near its centre, though not
// at it with 16 frames); its highlight sits at a vertex, up to
// half a spacing (~9 px) from the truth's, > 2 px RMS. Level 64 spaces them 0.125 apart, under the
// highlight's width: the lobe is sampled, and flicker and position error at least halve. Phong
// interpolates the plane's one normal and evaluates the model per pixel as the truth does: it
// differs by float rounding only (< 0.5/255 in peak, < 0.25 px in position).
TEST(MotionLecture, GouraudHighlightFlickersAndSwimsAtLevel16AndSettlesAt64WhilePhongTracksTheTruth) {
    MotionPath p;
    p.from = {-1, 0.8, 0.4}, p.to = {1, 0.8, 0.4}, p.frames = 16;
    auto s = study(lecture("gouraud_missed_highlight.json"), p, {Shading::gouraud, Shading::phong}, {16, 64});
    ASSERT_EQ(s.size(), 4u);
    const StabilitySummary &g16 = s[0], &p16 = s[1], &g64 = s[2], &p64 = s[3];
    EXPECT_GT(g16.flicker_max, 50.0);
    EXPECT_GT(g16.flicker_rms, 20.0);
    EXPECT_GT(g16.peak_swing, 100.0);
    EXPECT_LT(g64.peak_swing, 0.5 * g16.peak_swing);
    EXPECT_GT(g16.position_rms, 2.0);
    EXPECT_LT(g64.flicker_rms, 0.5 * g16.flicker_rms);
    EXPECT_LT(g64.position_rms, 0.5 * g16.position_rms);
    for (const StabilitySummary* ph : {&p16, &p64}) {
        EXPECT_LT(ph->flicker_max, 0.5);
        EXPECT_LT(ph->position_max, 0.25);
        EXPECT_EQ(ph->highlight_frames, 16);
    }
}

// gouraud_missed_spot: a 20-degree spot 2 above the plane (lit disc of radius 0.73 units, ~26 px
// at 128x128) moves 1.2 units along x. At level 8 the vertices are 1 unit (~36 px) apart, more
// than the disc's radius: Gouraud's lit area is a blend of at most a few lit vertices and its edge
// runs along the triangles, not the circle: the mean edge offset exceeds 2 px and, as vertices
// enter and leave the cone, the edge jumps: crawl > 0.5 px a frame. At level 64 (0.125 units,
// ~4.5 px) the edge is within a few pixels of the circle everywhere: the offset halves. Phong's lit
// area is the truth's (the plane's normal is exact, the cone test per pixel): < 0.05 px.
TEST(MotionLecture, SpotEdgeCrawlsUnderGouraudAtLevel8AndFollowsTheConeAtLevel64) {
    MotionPath p;
    p.from = {-0.6, 2, 0}, p.to = {0.6, 2, 0}, p.frames = 16;
    auto s = study(lecture("gouraud_missed_spot.json"), p, {Shading::gouraud, Shading::phong}, {8, 64});
    ASSERT_EQ(s.size(), 4u);
    const StabilitySummary &g8 = s[0], &p8 = s[1], &g64 = s[2], &p64 = s[3];
    EXPECT_EQ(g8.edge_frames, 16);
    EXPECT_GT(g8.edge_offset_mean, 2.0);
    EXPECT_GT(g8.crawl_rms, 0.5);
    EXPECT_LT(g64.edge_offset_mean, 0.5 * g8.edge_offset_mean);
    for (const StabilitySummary* ph : {&p8, &p64}) {
        EXPECT_LT(ph->edge_offset_max, 0.05);
        EXPECT_LT(ph->crawl_max, 0.05);
    }
}

// mach_bands: a 16-sided cylinder (level 8) turns one facet period, 22.5 deg, in 16 frames under a
// directional light; the exact cylinder does not change at all, so the truth is still. Flat
// shading gives each facet kd max(0, N.L): two neighbours whose normals are D apart differ by up
// to kd sin(D)... precisely kd (cos a - cos(a + D)) for both lit, largest kd cos(90 - D) next to
// the terminator (which faces the camera here, L = (-1, 0, 0.4)). As the facets turn through a full
// period some edge passes that place: a pixel jumps by ~0.8 cos(67.5 deg) = 0.31 (78/255); the
// bound below allows a third off for where pixels and frames fall. At level 32 (64 facets, D =
// 5.6 deg) the largest jump is 0.8 sin(5.6 deg) = 0.078 (20/255) at most. Gouraud and Phong change
// continuously with the turn (no value jumps at an edge), by far less per frame.
TEST(MotionLecture, FlatFacetsFlashWhenTheCylinderTurnsAndLessWhenFiner) {
    MotionPath p;
    p.target = MotionPath::Target::object;
    p.spin_deg = 22.5, p.frames = 16;
    auto s = study(lecture("mach_bands.json"), p, {Shading::flat, Shading::gouraud, Shading::phong}, {8, 32});
    ASSERT_EQ(s.size(), 6u);
    const StabilitySummary &f8 = s[0], &g8 = s[1], &p8 = s[2], &f32 = s[3];
    EXPECT_GT(f8.flash_max, 50.0);
    EXPECT_LT(f8.flash_max, 0.8 * std::cos(glm::radians(67.5)) * 255 + 1);
    EXPECT_LT(f32.flash_max, 0.8 * std::sin(glm::radians(5.625)) * 255 + 1);
    EXPECT_GT(f8.flash_max, 2.5 * f32.flash_max);
    EXPECT_GT(f8.flash_max, 5 * g8.flash_max);
    EXPECT_GT(f8.flash_max, 20 * p8.flash_max);
}

// glint motion: bad input is a usage error (exit 2) that writes nothing.
TEST(MotionCli, UnknownLightIsAUsageErrorAndWritesNothing) {
    auto dir = test::fresh_test_dir("motion_cli_");
    std::string scene = test::source_path("scenes/lecture/gouraud_missed_spot.json");
    test::CliRun r = test::run_cli("motion " + scene + " --out " + (dir / "out").string() +
                                   " --move light:3 --to 0,1,0 --frames 4 --size 32x32");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("--move light:3"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(dir / "out"));
    r = test::run_cli("motion " + scene + " --out " + (dir / "out").string() + " --move lamp:0 --to 0,1,0");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("--move: expected light:N"), std::string::npos) << r.out;
}

TEST(MotionCli, WritesTheTableChartsAndStripAndTheSameBytesTwice) {
    auto dir = test::fresh_test_dir("motion_cli_");
    std::string cmd = "motion " + test::source_path("scenes/lecture/gouraud_missed_highlight.json") +
                      " --move light:0 --from -1,0.8,0.4 --to 1,0.8,0.4 --frames 4 --size 48x48 --levels 16 "
                      "--strip 3 -q --out ";
    ASSERT_EQ(test::run_cli(cmd + (dir / "a").string()).code, 0);
    ASSERT_EQ(test::run_cli(cmd + (dir / "b").string()).code, 0);
    for (const char* f : {"motion.csv", "motion_peak.svg", "motion_flash.png", "motion_strip.png"}) {
        auto read = [](const std::filesystem::path& p) {
            std::string s;
            FILE* fp = std::fopen(p.c_str(), "rb");
            if (!fp) return s;
            char b[4096];
            size_t n;
            while ((n = std::fread(b, 1, sizeof b, fp)) > 0) s.append(b, n);
            std::fclose(fp);
            return s;
        };
        std::string a = read(dir / "a" / f), b = read(dir / "b" / f);
        EXPECT_FALSE(a.empty()) << f;
        EXPECT_EQ(a, b) << f;
    }
}

} // namespace
} // namespace glint
