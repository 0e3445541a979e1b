// `glint render --benchmark N`: the image as usual, then one JSON object on stdout with the warm
// frames' timing and the start-up breakdown (issue 9). Checked for shape and consistency, never for
// speed (speed claims come from bench/, not from tests).
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace glint {
namespace {

TEST(BenchmarkCli, PrintsOneJsonObjectAndWritesTheImage) {
    auto dir = test::fresh_test_dir("benchmark_cli.");
    auto out = dir / "a.png";
    auto run = test::run_cli("render " + test::source_path("scenes/many_lights.json") + " -o " + out.string() +
                                 " --size 96x64 --benchmark 4",
                             /*with_stderr=*/false);
    ASSERT_EQ(run.code, 0) << run.out;
    EXPECT_TRUE(std::filesystem::exists(out));
    nlohmann::json j = nlohmann::json::parse(run.out); // the whole of stdout is one object
    EXPECT_EQ(j.at("frames"), 4);
    EXPECT_EQ(j.at("width"), 96);
    EXPECT_EQ(j.at("height"), 64);
    EXPECT_EQ(j.at("shading"), "phong");
    EXPECT_EQ(j.at("lights"), 64);
    EXPECT_GT(j.at("triangles").get<int>(), 0);
    double median = j.at("median_ms"), min = j.at("min_ms");
    EXPECT_GT(min, 0.0);
    EXPECT_LE(min, median);
    EXPECT_NE(j.at("device").get<std::string>().find("llvmpipe"), std::string::npos);
    for (const char* k : {"device_ms", "instance_ms", "enumerate_ms", "vk_device_ms", "prepare_ms", "first_frame_ms",
                          "jit_estimate_ms", "write_ms"})
        EXPECT_GE(j.at("startup").at(k).get<double>(), 0.0) << k;
    EXPECT_LE(j.at("startup").at("instance_ms").get<double>() + j.at("startup").at("vk_device_ms").get<double>(),
              j.at("startup").at("device_ms").get<double>());
    // Ranged lights: the culled plan keeps far fewer than 64 evaluations per pixel.
    EXPECT_LT(j.at("lights_per_pixel").get<double>(), 64.0);
    EXPECT_GE(j.at("light_rects").get<int>(), 1);
    EXPECT_EQ(j.at("tiles").get<int>(), 1);
}

TEST(BenchmarkCli, RejectsAFrameCountOutOfRangeWithoutWriting) {
    auto dir = test::fresh_test_dir("benchmark_cli.");
    auto out = dir / "a.png";
    auto run = test::run_cli("render " + test::source_path("scenes/bench_sphere.json") + " -o " + out.string() +
                             " --benchmark 0");
    EXPECT_EQ(run.code, 2) << run.out;
    EXPECT_NE(run.out.find("--benchmark"), std::string::npos) << run.out;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(BenchmarkCli, LightCullingFlagsChangeNoPixel) {
    auto dir = test::fresh_test_dir("benchmark_cli.");
    std::string scene = test::source_path("scenes/many_lights.json");
    auto on = test::run_cli("render " + scene + " -q --size 128x128 -o " + (dir / "on.png").string());
    auto off =
        test::run_cli("render " + scene + " -q --size 128x128 --light-culling off -o " + (dir / "off.png").string());
    ASSERT_EQ(on.code, 0) << on.out;
    ASSERT_EQ(off.code, 0) << off.out;
    auto diff = test::run_cli("diff " + (dir / "off.png").string() + " " + (dir / "on.png").string() + " --fail 0");
    EXPECT_EQ(diff.code, 0) << diff.out;
    auto bad = test::run_cli("render " + scene + " -q -o " + (dir / "x.png").string() + " --light-cutoff -1");
    EXPECT_EQ(bad.code, 2) << bad.out;
    EXPECT_NE(bad.out.find("--light-cutoff"), std::string::npos) << bad.out;
}

} // namespace
} // namespace glint
