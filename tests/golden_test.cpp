// The project's own goldens: every lecture scene in every shading mode (128 px wide, tests/golden),
// checked as ONE `glint check tests/lecture_suite.json` run (one process, one device) instead of
// one ctest process per image. The suite's report stays in the build folder as a CI artefact:
// <build>/golden-suite/report.html, report.json, junit.xml, actual/.
//
// Blessing after a person has looked: glint check tests/lecture_suite.json --update (never under
// CI). The manifest carries the tolerance and its reason.
//
// EXPECT_IMAGE_MATCHES (golden.h) stays for unit tests; the last test here holds it to the same
// verdicts as the suite, since both go through glint/compare.h.
#include "golden.h"
#include "io/scene_json.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace glint {
namespace {

namespace fs = std::filesystem;

TEST(GoldenSuite, LectureScenesInEveryModeMatchTheirGoldensInOneCheckRun) {
    const fs::path out = fs::path(GLINT_BINARY_DIR) / "golden-suite";
    fs::remove_all(out);
    test::CliRun r = test::run_cli("check " + test::source_path("tests/lecture_suite.json") + " --out " + out.string());
    EXPECT_EQ(r.code, 0) << r.out << "\nreport: " << (out / "report.html");
    std::ifstream in(out / "report.json");
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json j = nlohmann::json::parse(text.str());
    // The cases the suite must hold, from the scene folder itself: every scene x 3 modes.
    std::set<std::string> expected;
    for (const auto& e : fs::directory_iterator(test::source_path("scenes/lecture")))
        if (e.path().extension() == ".json")
            for (const char* mode : {"flat", "gouraud", "phong"})
                expected.insert(e.path().stem().string() + "." + mode);
    std::set<std::string> got;
    for (const auto& c : j["cases"]) {
        got.insert(c["name"].get<std::string>());
        EXPECT_EQ(c["status"], "pass") << c["name"] << ": " << c["reason"];
        EXPECT_EQ(c["width"], 128) << c["name"];
        EXPECT_TRUE(fs::exists(c["golden"].get<std::string>())) << c["golden"];
    }
    EXPECT_EQ(got, expected);
    EXPECT_EQ(j["counts"]["pass"], expected.size());
    EXPECT_TRUE(j["orphan_goldens"].empty()) << "goldens no case uses: " << j["orphan_goldens"];
    EXPECT_TRUE(fs::exists(out / "junit.xml"));
    EXPECT_TRUE(fs::exists(out / "report.html"));
}

// The suite's tolerance (tests/lecture_suite.json), restated for the helper.
DiffPolicy lecture_policy() {
    DiffPolicy p;
    p.fail.threshold = 1.0 / 255.0;
    p.fail.percent = 0.1;
    p.fail.hard = 4.0 / 255.0;
    return p;
}

TEST(GoldenHelper, ExpectImageMatchesAgreesWithTheSuiteOnALectureGolden) {
    auto loaded = load_scene(test::source_path("scenes/lecture/specular_highlight.json"));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    Scene s = *loaded;
    const double aspect = double(s.render.width) / s.render.height;
    s.render.width = 128;
    s.render.height = std::max(1, int(std::lround(128 / aspect)));
    s.render.shading = Shading::phong;
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    auto img = r->render(s);
    ASSERT_TRUE(img.ok()) << img.error().message;
    EXPECT_IMAGE_MATCHES(*img, "golden.specular_highlight.phong", lecture_policy());
    // Five steps on one pixel is over the hard limit: the helper must say so.
    Image8 off = *img;
    off.at(10, 10)[0] = uint8_t(off.at(10, 10)[0] < 128 ? off.at(10, 10)[0] + 5 : off.at(10, 10)[0] - 5);
    const ::testing::AssertionResult bad =
        test::image_matches(off, "golden.specular_highlight.phong", lecture_policy());
    EXPECT_FALSE(bad);
    EXPECT_NE(std::string(bad.message()).find("--hard-fail"), std::string::npos) << bad.message();
}

} // namespace
} // namespace glint
