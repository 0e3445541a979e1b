// Per-object shading (Object::shading): one frame draws each mode's pipeline, and mixing changes
// no object's pixels. Each object's pixels in the mixed frame are byte-for-byte those of the same
// scene rendered uniformly in that object's mode, and the mixed frame matches its CPU twin
// (truth/pipeline_reference.h), which shades each triangle by its object's mode.
#include "io/scene_json.h"
#include "scene/world.h"
#include "test_util.h"
#include "truth/pipeline_reference.h"

#include <glint/renderer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace glint {
namespace {

Scene showcase(int size) {
    auto s = load_scene(test::source_path("scenes/showcase.json"));
    EXPECT_TRUE(s.ok()) << (s ? "" : s.error().message);
    Scene scene = s ? std::move(s.value()) : Scene{};
    scene.render.width = scene.render.height = size;
    scene.render.msaa = 1;
    return scene;
}

// The showcase's objects: red sphere, jade cube, gold sphere, floor, gold torus.
Scene mixed_showcase(int size) {
    Scene s = showcase(size);
    EXPECT_EQ(s.objects.size(), 5u);
    const Shading modes[5] = {Shading::phong, Shading::flat, Shading::gouraud, Shading::flat, Shading::gouraud};
    for (size_t i = 0; i < s.objects.size() && i < 5; ++i) s.objects[i].shading = modes[i];
    return s;
}

Image8 render8(Renderer& r, const Scene& s) {
    auto img = r.render(s);
    EXPECT_TRUE(img.ok()) << (img ? "" : img.error().message);
    return img ? std::move(img.value()) : Image8(1, 1);
}

// Object index per pixel, from the CPU twin's triangle buffer (UINT32_MAX: background).
std::vector<uint32_t> object_ids(const Scene& s, const WorldMesh& w) {
    PipelineReference ref = render_pipeline_reference(s, w);
    std::vector<uint32_t> ids(ref.triangle.size(), UINT32_MAX);
    for (size_t i = 0; i < ids.size(); ++i)
        if (ref.triangle[i] != UINT32_MAX) ids[i] = w.face_objects[w.triangle_faces[ref.triangle[i]]];
    return ids;
}

TEST(MixedShading, EachObjectGetsExactlyThePixelsOfItsOwnModeRenderedAlone) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene mixed = mixed_showcase(192);
    Image8 m = render8(*r, mixed);
    EXPECT_EQ(r->stats().pipelines_used, 3u); // flat, Gouraud, Phong
    Image8 uniform[3];
    for (Shading sh : {Shading::flat, Shading::gouraud, Shading::phong}) {
        Scene u = mixed;
        set_scene_shading(u, sh);
        uniform[int(sh)] = render8(*r, u);
    }
    WorldMesh w = build_world(mixed);
    std::vector<uint32_t> ids = object_ids(mixed, w);
    size_t counted[3] = {0, 0, 0}, differing = 0;
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x) {
            const size_t i = size_t(y) * m.width + x;
            if (ids[i] == UINT32_MAX) continue;
            const int mode = int(shading_of(mixed, mixed.objects[ids[i]]));
            ++counted[mode];
            if (std::memcmp(&m.rgba[4 * i], &uniform[mode].rgba[4 * i], 4) != 0) ++differing;
        }
    EXPECT_GT(counted[0], 5000u);
    EXPECT_GT(counted[1], 500u);
    EXPECT_GT(counted[2], 2000u);
    // Pixels where the ray caster and the rasteriser disagree on which object is in front are
    // few (edges between objects); any shading difference would cover whole objects.
    EXPECT_LT(differing, 60u) << "of " << counted[0] + counted[1] + counted[2];
    EXPECT_EQ(r->validation_messages(), 0u);
}

TEST(MixedShading, MixedFrameMatchesItsCpuTwinAwayFromEdges) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = mixed_showcase(160);
    s.lights.resize(3); // the area light's 16 samples add nothing the twin does not already test
    auto gpu = r->render_float(s);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    WorldMesh w = build_world(s);
    PipelineReference ref = render_pipeline_reference(s, w);
    std::vector<uint8_t> edges = face_edge_mask(ref, w);
    double max_error = 0;
    size_t pixels = 0;
    for (int y = 0; y < gpu->height; ++y)
        for (int x = 0; x < gpu->width; ++x) {
            if (edges[size_t(y) * gpu->width + x]) continue;
            ++pixels;
            for (int k = 0; k < 3; ++k)
                max_error = std::max(max_error, std::abs(double(gpu->at(x, y)[k]) - double(ref.image.at(x, y)[k])));
        }
    EXPECT_GT(pixels, 5000u);
    EXPECT_LT(max_error, 1e-4);
}

TEST(MixedShading, LightCullingSplitsOnlyThePhongObjectsAndChangesNoPixel) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    auto loaded = load_scene(test::source_path("scenes/many_lights.json"));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    Scene s = std::move(loaded.value());
    s.render.width = s.render.height = 192;
    ASSERT_GE(s.objects.size(), 2u);
    s.objects[0].shading = Shading::gouraud; // the rest stays Phong
    s.render.light_culling = false;
    Image8 all = render8(*r, s);
    s.render.light_culling = true;
    Image8 culled = render8(*r, s);
    EXPECT_GT(r->stats().light_rects, 1u);
    EXPECT_EQ(all.rgba, culled.rgba);
}

TEST(MixedShading, SceneFileChoosesShadingAndTessellationPerObject) {
    const std::string text = R"({
      "camera": {"eye": [0, 1, 4], "target": [0, 0, 0]},
      "materials": {"m": {"kd": [0.8, 0.8, 0.8]}},
      "objects": [
        {"shape": {"type": "plane", "size": 4}, "shading": "flat", "material": "m"},
        {"shape": {"type": "sphere"}, "tessellation": 12, "shading": "phong", "material": "m"},
        {"shape": {"type": "sphere", "segments": 24, "rings": 12}, "material": "m"}
      ],
      "lights": [{"type": "point", "position": [1, 3, 2]}]
    })";
    auto s = parse_scene(text, "mixed.json", ".");
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_EQ(s->objects[0].shading, Shading::flat);
    EXPECT_EQ(s->objects[1].shading, Shading::phong);
    EXPECT_FALSE(s->objects[2].shading.has_value());
    // Level 12: a sphere of 24 segments and 12 rings, as the explicit one.
    const auto& a = std::get<SphereShape>(s->objects[1].shape);
    const auto& b = std::get<SphereShape>(s->objects[2].shape);
    EXPECT_EQ(a.segments, b.segments);
    EXPECT_EQ(a.rings, b.rings);
    // The scene-wide override drops every object's own choice.
    Scene u = *s;
    set_scene_shading(u, Shading::gouraud);
    for (const Object& o : u.objects) EXPECT_EQ(shading_of(u, o), Shading::gouraud);
}

TEST(MixedShading, BadPerObjectChoicesNameTheField) {
    auto bad = [](const std::string& object) {
        auto s = parse_scene(R"({"objects": [)" + object + "]}", "bad.json", ".");
        EXPECT_FALSE(s.ok());
        return s ? std::string() : s.error().message;
    };
    EXPECT_NE(bad(R"({"shape": {"type": "sphere"}, "shading": "toon"})").find("objects[0].shading"), std::string::npos);
    EXPECT_NE(bad(R"({"shape": {"type": "sphere"}, "tessellation": 0})").find("objects[0].tessellation"),
              std::string::npos);
    EXPECT_NE(bad(R"({"shape": {"type": "sphere"}, "tessellation": 5000})").find("objects[0].tessellation"),
              std::string::npos);
}

} // namespace
} // namespace glint
