// Golden images of every lecture scene in every shading mode (128 px wide). See golden.h for how
// goldens are made and promoted.
#include "golden.h"
#include "io/scene_json.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace glint {
namespace {

// Tolerance, and why: lavapipe is deterministic on one machine (Render.SameSceneTwiceGives-
// IdenticalBytes), but another CPU's vector width or LLVM version can change float rounding in
// the shaders by ~1e-6, which flips a channel by one 8-bit step where the value sits on a .5
// boundary. So one step (1/255) is allowed anywhere; more than one step on 0.1% of the pixels, or
// four steps on any pixel, is a real change (a wrong normal, light or interpolation moves whole
// regions by far more).
DiffPolicy golden_policy() {
    DiffPolicy p;
    p.fail.threshold = 1.0 / 255.0;
    p.fail.percent = 0.1;
    p.fail.hard = 4.0 / 255.0;
    return p;
}

struct Case {
    std::string scene;
    Shading shading;
};

std::vector<Case> cases() {
    std::vector<Case> out;
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(test::source_path("scenes/lecture")))
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    for (const std::string& n : names)
        for (Shading s : {Shading::flat, Shading::gouraud, Shading::phong}) out.push_back({n, s});
    return out;
}

const char* name_of(Shading s) { return s == Shading::flat ? "flat" : s == Shading::gouraud ? "gouraud" : "phong"; }

void PrintTo(const Case& c, std::ostream* os) { *os << c.scene << "." << name_of(c.shading); }

class Golden : public ::testing::TestWithParam<Case> {};

TEST_P(Golden, LectureSceneMatchesGolden) {
    const Case& c = GetParam();
    auto loaded = load_scene(test::source_path("scenes/lecture/" + c.scene + ".json"));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    Scene s = *loaded;
    double aspect = double(s.render.width) / s.render.height;
    s.render.width = 128;
    s.render.height = std::max(1, int(std::lround(128 / aspect)));
    s.render.shading = c.shading;
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    auto img = r->render(s);
    ASSERT_TRUE(img.ok()) << img.error().message;
    EXPECT_IMAGE_MATCHES(*img, "golden." + c.scene + "." + name_of(c.shading), golden_policy());
}

INSTANTIATE_TEST_SUITE_P(Lecture, Golden, ::testing::ValuesIn(cases()), [](const auto& param_info) {
    return param_info.param.scene + "_" + name_of(param_info.param.shading);
});

} // namespace
} // namespace glint
