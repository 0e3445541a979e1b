// Per-tile light culling (render/light_tiles.h): the exact cull leaves Phong images byte-identical,
// the cutoff keeps every pixel within the bound it states, and the plan covers the image once.
#include "io/scene_json.h"
#include "model/punctual.h"
#include "render/frame_data.h"
#include "render/light_tiles.h"
#include "scene/world.h"
#include "test_util.h"

#include <glint/renderer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

namespace glint {
namespace {

Scene load(const std::string& relative, int size) {
    auto s = load_scene(test::source_path(relative));
    EXPECT_TRUE(s.ok()) << (s ? "" : s.error().message);
    Scene scene = s ? std::move(s.value()) : Scene{};
    scene.render.width = scene.render.height = size;
    scene.render.shading = Shading::phong;
    return scene;
}

struct Rendered {
    Image8 image;
    FrameStats stats;
};

Rendered render8(Renderer& r, const Scene& s) {
    auto img = r.render(s);
    EXPECT_TRUE(img.ok()) << (img ? "" : img.error().message);
    return {img ? std::move(img.value()) : Image8(1, 1), r.stats()};
}

// The scene rendered with light culling off, then on.
std::pair<Rendered, Rendered> render_without_and_with_culling(Renderer& r, Scene s) {
    s.render.light_culling = false;
    Rendered all = render8(r, s);
    s.render.light_culling = true;
    return {std::move(all), render8(r, s)};
}

bool same_bytes(const Image8& a, const Image8& b) {
    return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

TEST(LightTiles, ExactCullOfRangedLightsKeepsTheImageByteIdentical) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = load("scenes/many_lights.json", 256);
    auto [all, culled] = render_without_and_with_culling(*r, s);
    EXPECT_EQ(all.stats.light_rects, 1u);
    EXPECT_GT(culled.stats.light_rects, 1u);
    // 64 lights with 2.5-unit ranges over a 16-unit floor: most tiles need a handful.
    EXPECT_LT(culled.stats.lights_per_pixel, 16.0);
    EXPECT_TRUE(same_bytes(all.image, culled.image));
    EXPECT_EQ(r->validation_messages(), 0u);
}

TEST(LightTiles, ExactCullOfSpotConesKeepsTheImageByteIdentical) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    // A narrow GL spot and a smooth (KHR) spot over a floor; each lights a small disc.
    Scene s = load("scenes/lecture/spotlight_stage.json", 256);
    Light smooth = s.lights.at(0);
    for (const Light& l : s.lights)
        if (l.type == LightType::spot) smooth = l;
    ASSERT_EQ(smooth.type, LightType::spot) << "the lecture's stage scene has a spot";
    smooth.spot_form = SpotForm::smooth;
    smooth.position.x += 1.0;
    smooth.outer_cone_deg = 15;
    smooth.inner_cone_deg = 10;
    s.lights.push_back(smooth);
    auto [all, culled] = render_without_and_with_culling(*r, s);
    EXPECT_GT(culled.stats.light_rects, 1u) << "the spots' cones should leave tiles without them";
    EXPECT_TRUE(same_bytes(all.image, culled.image));
    EXPECT_EQ(r->validation_messages(), 0u);
}

TEST(LightTiles, CutoffMovesNoPixelByMoreThanItStates) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    // The same 64 lights without range windows: nothing is exactly zero anywhere, so only the
    // cutoff can drop lights, and it must drop some for the test to mean anything.
    Scene s = load("scenes/many_lights.json", 128);
    for (Light& l : s.lights) {
        l.range = 0;
        l.attenuation = {1, 0, 6};
    }
    s.render.light_culling = false;
    auto exact = r->render_float(s);
    ASSERT_TRUE(exact.ok());
    for (double e : {0.5, 2.0, 8.0}) {
        s.render.light_cutoff = e;
        auto cut = r->render_float(s);
        ASSERT_TRUE(cut.ok());
        EXPECT_LT(r->stats().lights_per_pixel, 64.0) << "cutoff " << e << " dropped nothing";
        double worst = 0;
        for (size_t i = 0; i < exact->rgba.size(); ++i)
            worst = std::max(worst, double(std::fabs(exact->rgba[i] - cut->rgba[i])));
        EXPECT_LE(worst, e / 255.0 + 1e-6) << "cutoff " << e;
        std::printf("[ measured ] light cutoff %.1f/255: %.2f lights per pixel of 64, max error %.3f/255\n", e,
                    r->stats().lights_per_pixel, worst * 255.0);
    }
    EXPECT_EQ(r->validation_messages(), 0u);
}

TEST(LightTiles, PlanCoversTheImageExactlyOnceAndDropsOnlyUnreachingLights) {
    Scene s = load("scenes/many_lights.json", 200); // 200: tiles at the edges are partial
    WorldMesh w = build_world(s);
    std::vector<PunctualLight> lights = punctual_lights(s.lights);
    LightTilePlan plan = plan_light_tiles(w, lights, s.materials, view_projection(s), 200, 200, {32, 0.0});
    ASSERT_FALSE(plan.trivial());
    std::vector<int> covered(200 * 200, 0);
    for (const LightRect& rect : plan.rects) {
        ASSERT_LT(rect.set, plan.sets.size());
        for (int y = rect.y; y < rect.y + rect.height; ++y)
            for (int x = rect.x; x < rect.x + rect.width; ++x) ++covered[size_t(y) * 200 + x];
        EXPECT_TRUE(std::is_sorted(rect.triangles.begin(), rect.triangles.end())) << "draw order is kept";
    }
    EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int c) { return c == 1; }));
    // A light missing from a rectangle's set must be out of range of every triangle drawn there.
    for (const LightRect& rect : plan.rects) {
        const auto& set = plan.sets[rect.set];
        for (uint32_t i = 0; i < lights.size(); ++i) {
            if (std::binary_search(set.begin(), set.end(), i)) continue;
            for (uint32_t t : rect.triangles)
                for (int k = 0; k < 3; ++k) {
                    dvec3 p = w.positions[w.triangles[3 * t + k]];
                    // Inside a triangle's box every point is within its vertices' reach; a vertex
                    // inside the range would contradict the drop.
                    ASSERT_GE(glm::length(p - lights[i].position), lights[i].range)
                        << "light " << i << " dropped from a rectangle whose triangle " << t << " it reaches";
                }
        }
    }
}

TEST(LightTiles, SceneWithoutLocalLightsIsNotSplit) {
    Scene s = load("scenes/bench_sphere.json", 128);
    s.lights.erase(
        std::remove_if(s.lights.begin(), s.lights.end(), [](const Light& l) { return l.type == LightType::spot; }),
        s.lights.end());
    WorldMesh w = build_world(s);
    LightTilePlan plan =
        plan_light_tiles(w, punctual_lights(s.lights), s.materials, view_projection(s), 128, 128, {32, 0.0});
    EXPECT_TRUE(plan.trivial()) << "point and directional lights without ranges reach everything";
    ASSERT_EQ(plan.rects.size(), 1u);
    EXPECT_EQ(plan.rects[0].triangles.size(), w.triangle_count());
}

} // namespace
} // namespace glint
