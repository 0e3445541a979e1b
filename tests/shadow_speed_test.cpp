// Shadows' speed against accuracy (issue 14): the sweep's shadow axes, the shadow term of the work
// model, and --quality auto's choice of the shadow maps' resolution and filter.
#include "accuracy/auto_quality.h"
#include "accuracy/configuration.h"
#include "accuracy/sweep.h"
#include "io/scene_json.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace glint {
namespace {

namespace fs = std::filesystem;

Scene small(const std::string& relative, int side) {
    auto loaded = load_scene(test::source_path(relative));
    EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
    Scene s = loaded.ok() ? *loaded : Scene{};
    s.render.width = s.render.height = side;
    return s;
}

// The layers each light type's map takes (model/shadow_maps.h), as the work model counts them.
TEST(ShadowWork, CountsOneLayerPerSpotAndDirectionalAndSixPerCube) {
    Scene s = small("scenes/bench_shadows.json", 64); // one casting 30-degree spot
    EXPECT_EQ(count_shadow_layers(s).layers, 1);
    s.lights[0].type = LightType::directional;
    EXPECT_EQ(count_shadow_layers(s).layers, 1);
    s.lights[0].type = LightType::point;
    EXPECT_EQ(count_shadow_layers(s).layers, 6);
    s.lights[0].type = LightType::area;
    s.lights[0].center = {0, 4, 0};
    s.lights[0].samples_u = s.lights[0].samples_v = 3;
    s.render.shadows.area = AreaShadows::per_sample;
    EXPECT_EQ(count_shadow_layers(s).layers, 9 * 6);
    EXPECT_EQ(count_shadow_layers(s).casting_lights, 9);
    s.render.shadows.area = AreaShadows::shared;
    EXPECT_EQ(count_shadow_layers(s).layers, 6);
    EXPECT_EQ(count_shadow_layers(s).casting_lights, 9);
    s.lights[0].shadows = false;
    EXPECT_EQ(count_shadow_layers(s).layers, 0);
}

TEST(ShadowWork, GrowsWithResolutionAndFilterAndIsZeroWithoutShadows) {
    Scene s = small("scenes/bench_shadows.json", 256);
    const double covered = 20000;
    double last = 0;
    for (int r : {256, 512, 1024, 2048}) {
        s.render.shadows.resolution = r;
        double w = shadow_work(s, covered);
        EXPECT_GT(w, last) << r;
        last = w;
    }
    s.render.shadows.filter = ShadowFilter::none;
    double none = shadow_work(s, covered);
    s.render.shadows.filter = ShadowFilter::smooth;
    EXPECT_GT(shadow_work(s, covered), none);
    const double with = work_estimate(s, covered), shadows = shadow_work(s, covered);
    s.lights[0].shadows = false;
    EXPECT_EQ(shadow_work(s, covered), 0.0);
    EXPECT_NEAR(with - work_estimate(s, covered), shadows, 1e-6 * with); // the only difference
}

TEST(ShadowWork, ConfigurationAppliesAndLabelsTheShadowAxes) {
    Scene s = small("scenes/bench_shadows.json", 64);
    Configuration c{Shading::phong, 0, 0, 512, int(ShadowFilter::smooth), 2.5};
    Scene a = apply_configuration(s, c);
    EXPECT_EQ(a.render.shadows.resolution, 512);
    EXPECT_EQ(a.render.shadows.filter, ShadowFilter::smooth);
    EXPECT_EQ(a.render.shadows.bias, 2.5);
    EXPECT_EQ(a.render.shadows.slope_bias, s.render.shadows.slope_bias); // not an axis
    EXPECT_EQ(configuration_label(c), "P- r512 smooth b2.5");
    Scene kept = apply_configuration(s, {Shading::phong, 0, 0});
    EXPECT_EQ(kept.render.shadows.resolution, s.render.shadows.resolution);
    EXPECT_EQ(kept.render.shadows.filter, s.render.shadows.filter);
    EXPECT_EQ(kept.render.shadows.bias, s.render.shadows.bias);
}

TEST(ShadowSweep, VariesResolutionFilterAndBiasOnAShadowedScene) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = small("scenes/shadows_coarse_none.json", 48);
    SweepOptions o;
    o.shadings = {Shading::phong};
    o.levels = {8};
    o.shadow_resolutions = {32, 256};
    o.shadow_filters = {ShadowFilter::none, ShadowFilter::pcf};
    o.shadow_biases = {0.0, 1.0};
    o.frames = 1;
    auto res = run_sweep(*r, s, o);
    ASSERT_TRUE(res.ok()) << res.error().message;
    EXPECT_TRUE(res->has_shadows);
    ASSERT_EQ(res->points.size(), 2u * 2u * 2u);
    std::set<std::string> labels;
    for (const SweepPoint& p : res->points) {
        labels.insert(configuration_label(p.config));
        EXPECT_GT(p.shadow_work, 0.0);
        EXPECT_GE(p.work, p.shadow_work);
        EXPECT_GT(p.median_ms, 0.0);
    }
    EXPECT_EQ(labels.size(), res->points.size()); // every point a different configuration
    // Bias fastest, then filter, then resolution; a 256 map costs more than a 32 one.
    EXPECT_EQ(res->points[0].config.shadow_resolution, 32);
    EXPECT_EQ(res->points[1].config.shadow_bias, 1.0);
    EXPECT_EQ(res->points[2].config.shadow_filter, int(ShadowFilter::pcf));
    EXPECT_GT(res->points[4].shadow_work, res->points[0].shadow_work);
    EXPECT_EQ(r->validation_messages(), 0u);
}

TEST(ShadowSweep, IgnoresTheShadowAxesWhenNoLightCasts) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = small("scenes/shadows_coarse_none.json", 32);
    for (Light& l : s.lights) l.shadows = false;
    s.render.shadows.all = false;
    SweepOptions o;
    o.shadings = {Shading::phong};
    o.levels = {8};
    o.shadow_resolutions = {32, 256};
    o.shadow_filters = {ShadowFilter::none, ShadowFilter::pcf};
    o.frames = 1;
    auto res = run_sweep(*r, s, o);
    ASSERT_TRUE(res.ok()) << res.error().message;
    EXPECT_FALSE(res->has_shadows);
    ASSERT_EQ(res->points.size(), 1u);
    EXPECT_EQ(res->points[0].shadow_work, 0.0);
}

TEST(ShadowAutoQuality, ChoosesAResolutionAndFilterFromTheListAndAppliesThem) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = small("scenes/shadows_coarse_none.json", 64);
    AutoQualityOptions o;
    o.tolerance = 2.0;
    o.model.pixels = 1024;
    o.shadow_resolutions = {128, 512};
    o.shadow_filters = {ShadowFilter::none, ShadowFilter::pcf};
    auto a = choose_quality(*r, s, o);
    ASSERT_TRUE(a.ok()) << a.error().message;
    std::printf("  %s\n", a->reason.c_str());
    EXPECT_TRUE(a->shadows);
    EXPECT_TRUE(a->shadow_resolution == 128 || a->shadow_resolution == 512) << a->shadow_resolution;
    EXPECT_TRUE(a->shadow_filter == ShadowFilter::none || a->shadow_filter == ShadowFilter::pcf);
    EXPECT_GE(a->shadow_candidates, 1u);
    EXPECT_LE(a->shadow_candidates, 4u);
    EXPECT_GT(a->shadow_work, 0.0);
    EXPECT_NE(a->reason.find("shadows: "), std::string::npos);
    Scene applied = apply_choice(s, *a);
    EXPECT_EQ(applied.render.shadows.resolution, a->shadow_resolution);
    EXPECT_EQ(applied.render.shadows.filter, a->shadow_filter);
    EXPECT_EQ(applied.render.shadows.bias, s.render.shadows.bias); // kept
    // Deterministic: the same scene chooses the same again.
    auto b = choose_quality(*r, s, o);
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(b->shadow_resolution, a->shadow_resolution);
    EXPECT_EQ(b->shadow_filter, a->shadow_filter);
    EXPECT_EQ(b->work, a->work);
    EXPECT_EQ(r->validation_messages(), 0u);
}

TEST(ShadowAutoQuality, LeavesAShadowlessSceneAsItWas) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = small("scenes/shadows_coarse_none.json", 48);
    for (Light& l : s.lights) l.shadows = false;
    s.render.shadows.all = false; // the file's render.shadows object turns every light on
    AutoQualityOptions o;
    o.tolerance = 2.0;
    o.model.pixels = 1024;
    auto a = choose_quality(*r, s, o);
    ASSERT_TRUE(a.ok()) << a.error().message;
    EXPECT_FALSE(a->shadows);
    EXPECT_EQ(a->shadow_candidates, 0u);
    EXPECT_EQ(apply_choice(s, *a).render.shadows.resolution, s.render.shadows.resolution);
    EXPECT_EQ(a->reason.find("shadows: "), std::string::npos);
}

class ShadowSweepCli : public ::testing::Test {
protected:
    fs::path dir;
    void SetUp() override { dir = test::fresh_test_dir("shadow-sweep-"); }
};

TEST_F(ShadowSweepCli, WritesOneRowPerShadowSettingWithItsColumns) {
    test::CliRun r = test::run_cli("sweep " + test::source_path("scenes/shadows_coarse_none.json") + " --out " +
                                   (dir / "sw").string() +
                                   " --size 40x40 --shadings phong --levels 8 --shadow-resolutions 32,128 "
                                   "--shadow-filters none,smooth --frames 1 -q");
    ASSERT_EQ(r.code, 0) << r.out;
    std::ifstream csv(dir / "sw" / "sweep.csv");
    std::string header, line;
    ASSERT_TRUE(std::getline(csv, header));
    EXPECT_NE(header.find(",shadow_resolution,shadow_filter,shadow_bias,shadow_work"), std::string::npos) << header;
    std::set<std::string> settings;
    int rows = 0;
    while (std::getline(csv, line)) {
        ++rows;
        // ...,shadow_resolution,shadow_filter,shadow_bias,shadow_work: the last four fields.
        size_t p = line.size();
        for (int k = 0; k < 4; ++k) p = line.rfind(',', p - 1);
        std::string tail = line.substr(p + 1);
        settings.insert(tail.substr(0, tail.find(',', tail.find(',') + 1)));
    }
    EXPECT_EQ(rows, 4);
    EXPECT_EQ(settings, (std::set<std::string>{"32,none", "32,smooth", "128,none", "128,smooth"}));
}

TEST_F(ShadowSweepCli, AutoRowCarriesTheChosenShadowSettings) {
    test::CliRun r =
        test::run_cli("sweep " + test::source_path("scenes/shadows_coarse_none.json") + " --out " +
                      (dir / "sw").string() + " --size 32x32 --shadings phong --levels 8 --frames 1 --auto 2 -q");
    ASSERT_EQ(r.code, 0) << r.out;
    std::ifstream csv(dir / "sw" / "sweep.csv");
    std::string line, last;
    while (std::getline(csv, line)) last = line;
    ASSERT_EQ(last.rfind("auto 2,", 0), 0u) << last;
    size_t p = last.size();
    for (int k = 0; k < 4; ++k) p = last.rfind(',', p - 1);
    const std::string tail = last.substr(p + 1); // resolution,filter,bias,shadow_work
    const std::string resolution = tail.substr(0, tail.find(','));
    EXPECT_TRUE(resolution == "256" || resolution == "512" || resolution == "1024" || resolution == "2048") << last;
    const std::string filter =
        tail.substr(resolution.size() + 1, tail.find(',', resolution.size() + 1) - resolution.size() - 1);
    EXPECT_TRUE(filter == "none" || filter == "pcf" || filter == "smooth") << last;
}

TEST_F(ShadowSweepCli, RejectsAnUnknownFilterAndAResolutionOutOfRange) {
    const std::string scene = test::source_path("scenes/shadows_coarse_none.json");
    test::CliRun bad =
        test::run_cli("sweep " + scene + " --out " + (dir / "a").string() + " --shadow-filters pcf,blur");
    EXPECT_EQ(bad.code, 2) << bad.out;
    EXPECT_NE(bad.out.find("--shadow-filters"), std::string::npos) << bad.out;
    EXPECT_NE(bad.out.find("'blur'"), std::string::npos) << bad.out;
    EXPECT_FALSE(fs::exists(dir / "a"));
    test::CliRun low = test::run_cli("sweep " + scene + " --out " + (dir / "b").string() + " --shadow-resolutions 8");
    EXPECT_EQ(low.code, 2) << low.out;
    EXPECT_NE(low.out.find("--shadow-resolutions"), std::string::npos) << low.out;
    EXPECT_FALSE(fs::exists(dir / "b"));
}

} // namespace
} // namespace glint
