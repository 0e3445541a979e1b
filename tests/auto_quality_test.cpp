// --quality auto on the lecture scenes: the chosen configuration meets the tolerance at full size
// against the full-size ground truth, and costs less than the most accurate configuration.
#include "accuracy/auto_quality.h"
#include "accuracy/sweep.h"
#include "io/scene_json.h"
#include "test_util.h"
#include "truth/ground_truth.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

class AutoQuality : public ::testing::TestWithParam<const char*> {};

TEST_P(AutoQuality, ChoiceMeetsToleranceAndIsCheaperThanTheMostAccurate) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    auto loaded = load_scene(test::source_path(std::string("scenes/lecture/") + GetParam()));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    Scene s = *loaded;
    double aspect = double(s.render.width) / s.render.height;
    s.render.width = 256;
    s.render.height = int(256 / aspect);
    s.render.msaa = 1;
    AutoQualityOptions o;
    o.tolerance = 1.0;
    auto choice = choose_quality(*r, s, o);
    ASSERT_TRUE(choice.ok()) << choice.error().message;
    std::printf("  %s: %s\n", GetParam(), choice->reason.c_str());
    ASSERT_TRUE(choice->met);
    TruthOptions to;
    to.coverage_samples = 4;
    GroundTruth truth = render_ground_truth(s, to);
    auto img = r->render_float(apply_choice(s, *choice));
    ASSERT_TRUE(img.ok());
    double e = error_against_truth(*img, truth, false, false).mean;
    std::printf("  %s: full-size image-scope error %.3f/255 (predicted %.3f)\n", GetParam(), e, choice->predicted);
    EXPECT_LE(e, o.tolerance);
    EXPECT_LT(choice->work, choice->most_accurate_work);
    EXPECT_EQ(r->validation_messages(), 0u);
}

INSTANTIATE_TEST_SUITE_P(LectureScenes, AutoQuality,
                         ::testing::Values("specular_highlight.json", "tube_light.json", "grid_shininess.json",
                                           "mach_bands.json", "positional_light.json", "spotlight_stage.json",
                                           "cube_averaged_normals.json"),
                         [](const auto& param_info) {
                             std::string n = param_info.param;
                             n = n.substr(0, n.find('.'));
                             for (char& c : n)
                                 if (c == '_') c = 'X';
                             return n;
                         });

} // namespace
} // namespace glint
