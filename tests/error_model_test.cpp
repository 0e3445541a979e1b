// The predictive error model (accuracy/error_model.h) and the per-object chooser
// (accuracy/auto_quality.h): predictions order the options as the lecture says they must, track
// the measured error, and the chooser mixes modes where a scene's objects need different ones.
#include "accuracy/auto_quality.h"
#include "accuracy/error_model.h"
#include "accuracy/sweep.h"
#include "io/scene_json.h"
#include "test_util.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

Scene lecture(const std::string& name, int size) {
    auto s = load_scene(test::source_path("scenes/lecture/" + name));
    EXPECT_TRUE(s.ok()) << (s ? "" : s.error().message);
    Scene scene = s ? std::move(s.value()) : Scene{};
    double aspect = double(scene.render.width) / scene.render.height;
    scene.render.width = size;
    scene.render.height = int(size / aspect);
    scene.render.msaa = 1;
    return scene;
}

const ObjectOption& option(const ObjectErrors& o, Shading s, int level) {
    for (const ObjectOption& c : o.options)
        if (c.shading == s && c.level == level) return c;
    ADD_FAILURE() << "no option " << int(s) << " L" << level << " for " << o.name;
    return o.options.front();
}

TEST(ErrorModel, HighlightOnACoarseSphereOrdersTheModesAsTheLectureDoes) {
    // One shiny sphere: at a coarse level flat is worst, Gouraud misses the highlight, Phong
    // gets it; refining helps Gouraud the most.
    Scene s = lecture("specular_highlight.json", 256);
    ErrorModel m = predict_errors(s, 1);
    ASSERT_EQ(m.objects.size(), 1u);
    const ObjectErrors& o = m.objects[0];
    EXPECT_GT(o.pixels, 1000);
    EXPECT_GT(option(o, Shading::flat, 8).error, option(o, Shading::gouraud, 8).error);
    EXPECT_GT(option(o, Shading::gouraud, 8).error, 2 * option(o, Shading::phong, 8).error);
    EXPECT_LT(option(o, Shading::gouraud, 32).error, 0.5 * option(o, Shading::gouraud, 8).error);
    // Work: flat evaluates polygons, Gouraud vertices, Phong pixels.
    EXPECT_LT(option(o, Shading::flat, 8).points, option(o, Shading::gouraud, 8).points);
    EXPECT_DOUBLE_EQ(option(o, Shading::phong, 8).points, o.pixels);
}

TEST(ErrorModel, AreaLightErrorFallsWithItsSampleCount) {
    Scene s = lecture("tube_light.json", 192);
    ErrorModel m = predict_errors(s, 1);
    ASSERT_EQ(m.lights.size(), 1u);
    const auto& opts = m.lights[0].options;
    ASSERT_GE(opts.size(), 5u);
    EXPECT_GT(opts.front().error, 4 * opts.back().error); // 1 sample against 64
    EXPECT_GT(opts[0].error, opts[2].error);
    EXPECT_GT(opts[2].error, opts[4].error);
}

TEST(ErrorModel, PredictionTracksTheMeasuredErrorOfEveryOption) {
    // For several uniform options, the predicted sum against the full-size image-scope error
    // measured against the full truth: within a factor of 2 wherever the error is visible.
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = lecture("spotlight_stage.json", 256);
    ErrorModel m = predict_errors(s, 1);
    TruthOptions to;
    to.coverage_samples = 4;
    GroundTruth truth = render_ground_truth(s, to);
    size_t checked = 0;
    for (Shading sh : {Shading::flat, Shading::gouraud, Shading::phong})
        for (int level : {8, 32}) {
            AutoQualityChoice c;
            double predicted = 0;
            for (const ObjectErrors& o : m.objects) {
                const ObjectOption& op = option(o, sh, level);
                c.objects.push_back({o.name, sh, level, op.error, 0, 0, {}});
                predicted += op.error;
            }
            auto img = r->render_float(apply_choice(s, c));
            ASSERT_TRUE(img.ok());
            double measured = error_against_truth(*img, truth, false, false).mean;
            std::printf("  %s L%d: predicted %.3f, measured %.3f\n", shading_name(sh), level, predicted, measured);
            if (measured < 0.1) continue;
            ++checked;
            EXPECT_LT(predicted, 2 * measured);
            EXPECT_GT(predicted, 0.5 * measured);
        }
    EXPECT_GE(checked, 3u);
}

TEST(ErrorModel, InteriorScopeLeavesSilhouettesOut) {
    Scene s = lecture("specular_highlight.json", 192);
    ErrorModelOptions interior;
    interior.image_scope = false;
    ErrorModel a = predict_errors(s, 1), b = predict_errors(s, 1, interior);
    size_t edges = 0;
    for (const SampledPixel& p : a.samples) edges += p.edge;
    EXPECT_GT(edges, 20u);
    for (const SampledPixel& p : b.samples) EXPECT_FALSE(p.edge);
    EXPECT_EQ(b.samples.size() + edges, a.samples.size());
}

TEST(AutoQualityPerObject, MixesModesWhereObjectsNeedDifferentOnes) {
    // The spot stage: a floor whose spot edge needs fine polygons or per-pixel lighting, and a
    // sphere. The choice meets E at full size and costs no more than the cheapest uniform
    // choice the same model finds.
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = lecture("spotlight_stage.json", 256);
    AutoQualityOptions o;
    o.tolerance = 1.0;
    auto c = choose_quality(*r, s, o);
    ASSERT_TRUE(c.ok()) << c.error().message;
    std::printf("  %s\n", c->reason.c_str());
    ASSERT_TRUE(c->met);
    EXPECT_LE(c->predicted, o.tolerance * o.margin + 1e-9);
    ASSERT_GT(c->uniform_work, 0);
    EXPECT_LE(c->work, c->uniform_work + 1e-9);
    TruthOptions to;
    to.coverage_samples = 4;
    GroundTruth truth = render_ground_truth(s, to);
    EXPECT_LE(error_against_truth(c->image, truth, false, false).mean, o.tolerance);
    EXPECT_EQ(r->validation_messages(), 0u);
}

} // namespace
} // namespace glint
