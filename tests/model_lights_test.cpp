// glTF files with KHR_lights_punctual as a PBR viewer shows them: candela over pi (the Lambert
// factor) and Khronos PBR Neutral by default (io/model_scene.h). LightsPoint washed out before
// (the issue measured 55-59% of its floor pure white); under the default it keeps its colours.
// Goldens of both atteneder test models, looked at before they were committed.
#include "golden.h"
#include "test_util.h"

#include <glint/scene_file.h>

#include <gtest/gtest.h>

#include <string>

namespace glint {
namespace {

Scene lights_model(const std::string& name, int size) {
    auto s = load_scene_file(test::source_path("tests/data/gltf/" + name + "/" + name + ".gltf"));
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
    if (!s) return {};
    s->render.width = s->render.height = size;
    return *s;
}

// Share of the drawn pixels (the floor: alpha 1 on a transparent background) that are pure white.
double white_share(Renderer& r, Scene s) {
    s.render.transparent_background = true;
    auto img = r.render(s);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().message);
    if (!img) return 1;
    size_t drawn = 0, white = 0;
    for (int y = 0; y < img->height; ++y)
        for (int x = 0; x < img->width; ++x) {
            const uint8_t* p = img->at(x, y);
            if (p[3] == 0) continue;
            ++drawn;
            white += p[0] == 255 && p[1] == 255 && p[2] == 255;
        }
    EXPECT_GT(drawn, size_t(img->width) * img->height / 10); // the plane fills about 13% of the frame
    return drawn ? double(white) / double(drawn) : 1;
}

DiffPolicy golden_policy() { // the lecture goldens' tolerance (tests/lecture_suite.json)
    DiffPolicy p;
    p.fail.threshold = 1.0 / 255.0;
    p.fail.percent = 0.1;
    p.fail.hard = 4.0 / 255.0;
    return p;
}

TEST(ModelLights, LightsPointFloorIsNoLongerWashedOutWhite) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = lights_model("LightsPoint", 128);
    const double now = white_share(*r, s);
    // What it was: intensities taken as unitless multipliers (x pi of today's) and no tone map.
    Scene before = s;
    for (Light& l : before.lights) l.diffuse = l.specular = l.diffuse * 3.14159265358979323846;
    before.render.tone_map = ToneMap::none;
    const double then = white_share(*r, before);
    Scene units_only = s; // the candela / pi conversion without the tone map
    units_only.render.tone_map = ToneMap::none;
    const double units = white_share(*r, units_only);
    std::printf("  LightsPoint pure-white floor pixels: before %.1f%%, units alone %.1f%%, now %.2f%%\n", 100 * then,
                100 * units, 100 * now);
    EXPECT_GT(then, 0.4); // the measure sees the washed-out image the issue describes
    EXPECT_LT(now, 0.01);
    EXPECT_EQ(r->validation_messages(), 0u);
}

TEST(ModelLights, LightsPointAndLightsSpotMatchTheirGoldens) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    for (const char* name : {"LightsPoint", "LightsSpot"}) {
        Scene s = lights_model(name, 256);
        auto img = r->render(s);
        ASSERT_TRUE(img.ok()) << img.error().message;
        EXPECT_IMAGE_MATCHES(*img, std::string("gltf_lights/golden.") + name + ".khr-pbr-neutral", golden_policy());
    }
    EXPECT_EQ(r->validation_messages(), 0u);
}

} // namespace
} // namespace glint
