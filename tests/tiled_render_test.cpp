// Tiled rendering (RendererOptions::max_tile, render/resource_budget.h's plan_tiles): a frame
// drawn in tiles matches the frame drawn in one pass (to 1/255 in a few values; see below), in
// every shading mode, with MSAA, with light culling's scissored rectangles crossing tile edges, and
// at sizes that are not a multiple of the tile; and a frame too large for one pass is planned in
// tiles instead of refused.
#include "io/scene_json.h"
#include "render/frame_data.h"
#include "render/resource_budget.h"
#include "test_util.h"

#include <glint/renderer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace glint {
namespace {

std::unique_ptr<Renderer> tiled_renderer(uint32_t max_tile) {
    RendererOptions o;
    o.device.validation = true;
    o.pipeline_cache = false;
    o.max_tile = max_tile;
    auto r = Renderer::create(o);
    if (!r) {
        ADD_FAILURE() << r.error().message;
        return nullptr;
    }
    return std::move(r.value());
}

Scene load(const std::string& relative, int width, int height) {
    auto s = load_scene(test::source_path(relative));
    EXPECT_TRUE(s.ok()) << (s ? "" : s.error().message);
    Scene scene = s ? std::move(s.value()) : Scene{};
    scene.render.width = width;
    scene.render.height = height;
    return scene;
}

// The first pixel where two images differ, for the failure message.
std::string first_difference(const Image8& a, const Image8& b) {
    if (a.width != b.width || a.height != b.height) return "sizes differ";
    for (size_t i = 0; i < a.rgba.size(); ++i)
        if (a.rgba[i] != b.rgba[i]) {
            const size_t p = i / 4;
            return "pixel (" + std::to_string(p % size_t(a.width)) + ", " + std::to_string(p / size_t(a.width)) +
                   ") channel " + std::to_string(i % 4) + ": " + std::to_string(a.rgba[i]) + " vs " +
                   std::to_string(b.rgba[i]);
        }
    return "none";
}

// How many channel values differ, and by how much at most.
std::string difference_summary(const Image8& a, const Image8& b) {
    size_t n = 0;
    int worst = 0;
    for (size_t i = 0; i < a.rgba.size() && i < b.rgba.size(); ++i)
        if (a.rgba[i] != b.rgba[i]) {
            ++n;
            worst = std::max(worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
        }
    return std::to_string(n) + " of " + std::to_string(a.rgba.size()) + " values differ, by at most " +
           std::to_string(worst);
}

struct Case {
    const char* scene;
    Shading shading;
    int msaa;
};

class TiledRender : public ::testing::TestWithParam<Case> {
protected:
    static std::string test_name() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }
};

// lavapipe sets up each triangle's attribute planes relative to the framebuffer's origin, in
// float, so moving the origin by the tile's offset re-rounds an interpolated value now and then: a
// few values in 10^5 come out 1/255 apart (flat shading, whose inputs are not interpolated, is
// exact). That is the bound held here; a tiled frame is as deterministic as any other.
TEST_P(TiledRender, MatchesOnePassToOneStepInAFewValues) {
    const Case c = GetParam();
    auto whole = test::make_renderer();
    auto tiled = tiled_renderer(128);
    ASSERT_TRUE(whole && tiled);
    // 450 x 330: three and a half tiles across, two and a half down.
    Scene s = load(c.scene, 450, 330);
    set_scene_shading(s, c.shading);
    s.render.msaa = c.msaa;
    auto a = whole->render(s);
    ASSERT_TRUE(a.ok()) << a.error().message;
    EXPECT_EQ(whole->stats().tiles, 1u);
    auto b = tiled->render(s);
    ASSERT_TRUE(b.ok()) << b.error().message;
    EXPECT_EQ(tiled->stats().tiles, 4u * 3u);
    ASSERT_EQ(a->rgba.size(), b->rgba.size());
    size_t differing = 0;
    int worst = 0;
    for (size_t i = 0; i < a->rgba.size(); ++i) {
        const int d = std::abs(int(a->rgba[i]) - int(b->rgba[i]));
        differing += d != 0;
        worst = std::max(worst, d);
    }
    std::printf("[ tiles ] %s: %s\n", test_name().c_str(), difference_summary(*a, *b).c_str());
    EXPECT_LE(worst, 1) << "first difference: " << first_difference(*a, *b);
    EXPECT_LE(differing, a->rgba.size() / 10000) << difference_summary(*a, *b);
    if (c.shading == Shading::flat) {
        EXPECT_EQ(differing, 0u) << first_difference(*a, *b);
    }
    // The tiled frame again: the same bytes.
    auto again = tiled->render(s);
    ASSERT_TRUE(again.ok());
    EXPECT_TRUE(again->rgba == b->rgba);
    EXPECT_EQ(tiled->validation_messages(), 0u);
}

const Case kCases[] = {
    {"scenes/showcase.json", Shading::phong, 1},
    {"scenes/showcase.json", Shading::gouraud, 1},
    {"scenes/showcase.json", Shading::flat, 1},
    {"scenes/showcase.json", Shading::phong, 4},
    {"scenes/lecture/spotlight_stage.json", Shading::phong, 1},
    {"scenes/many_lights.json", Shading::phong, 1},
    {"scenes/lecture/mach_bands.json", Shading::gouraud, 4},
};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
    std::string name = info.param.scene;
    name = name.substr(name.rfind('/') + 1);
    name = name.substr(0, name.find('.'));
    const char* modes[] = {"flat", "gouraud", "phong"};
    return name + "_" + modes[int(info.param.shading)] + "_msaa" + std::to_string(info.param.msaa);
}

INSTANTIATE_TEST_SUITE_P(Scenes, TiledRender, ::testing::ValuesIn(kCases), case_name);

// Light culling splits many_lights into scissored rectangles; tiles cut them again.
TEST(TiledRenderStats, CulledRectanglesAreCutAtTileEdges) {
    auto tiled = tiled_renderer(64);
    ASSERT_TRUE(tiled);
    Scene s = load("scenes/many_lights.json", 256, 256);
    ASSERT_TRUE(tiled->render(s).ok());
    EXPECT_GT(tiled->stats().light_rects, 1u);
    EXPECT_EQ(tiled->stats().tiles, 16u);
}

// The scene: 16384^2 with 4x MSAA needs a 4 GiB multisampled target, twice what lavapipe
// can allocate at once. It is planned in 4096^2 tiles (1 GiB of multisampled colour each) instead
// of refused; a frame whose image itself is too large is still refused, with the reason.
TEST(TiledRenderStats, HugeFrameIsPlannedInTilesNotRefused) {
    Scene s;
    s.render.width = s.render.height = 16384;
    s.render.msaa = 4;
    FrameData data;
    const DeviceMemoryLimits lavapipe{uint64_t(2) << 30, uint64_t(2) << 30};
    EXPECT_FALSE(check_frame_budget(s, estimate_frame(s, data, false), lavapipe).ok());
    auto plan = plan_tiles(s, data, false, lavapipe, 0);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    EXPECT_EQ(plan->tile, 4096u);
    EXPECT_EQ(plan->count(), 16u);
    EXPECT_TRUE(check_frame_budget(s, estimate_frame(s, data, false, plan->tile), lavapipe).ok());

    // One pass where one pass fits.
    Scene small = s;
    small.render.width = small.render.height = 2048;
    auto one = plan_tiles(small, data, false, lavapipe, 0);
    ASSERT_TRUE(one.ok());
    EXPECT_EQ(one->count(), 1u);

    // A float 16384^2 image is 4 GiB of host memory: no tile size helps.
    auto fl = plan_tiles(s, data, true, lavapipe, 0);
    ASSERT_FALSE(fl.ok());
    EXPECT_NE(fl.error().message.find("the image is too large: 16384x16384 with msaa 4 is 4.0 GiB as float RGBA"),
              std::string::npos)
        << fl.error().message;
}

} // namespace
} // namespace glint
