// The Vulkan pipeline variants against their CPU twin (truth/pipeline_reference.h): each shading
// mode draws what its definition says, pixel by pixel.
#include "model/tone_map.h"
#include "scene/shading_names.h"
#include "scene/world.h"
#include "test_util.h"
#include "truth/pipeline_reference.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

namespace glint {
namespace {

Scene sphere_scene(Shading shading, int segments = 32, int rings = 16) {
    Scene s;
    s.camera.eye = {0.3, 0.8, 3.2};
    s.camera.target = {0, 0, 0};
    s.camera.fov_y_deg = 40;
    s.render.width = 160;
    s.render.height = 160;
    s.render.shading = shading;
    s.render.background = {0.1, 0.1, 0.1};
    s.global_ambient = dvec3(0.1);
    Material m;
    m.ka = {0.2, 0.05, 0.05};
    m.kd = {0.8, 0.2, 0.15};
    m.ks = dvec3(0.6);
    m.shininess = 40;
    s.materials.push_back(m);
    Object o;
    o.shape = SphereShape{1.0, segments, rings};
    s.objects.push_back(o);
    Light point;
    point.type = LightType::point;
    point.position = {2, 3, 3};
    point.attenuation = {1, 0, 0.02};
    s.lights.push_back(point);
    Light spot;
    spot.type = LightType::spot;
    spot.position = {-2, 1, 2};
    spot.direction = glm::normalize(dvec3(2, -1, -2));
    spot.cutoff_deg = 25;
    spot.exponent = 4;
    spot.diffuse = {0.3, 0.4, 0.9};
    s.lights.push_back(spot);
    Light dir;
    dir.type = LightType::directional;
    dir.direction = {0.5, -1, -0.3};
    dir.diffuse = dvec3(0.2);
    dir.specular = dvec3(0.2);
    s.lights.push_back(dir);
    return s;
}

struct Comparison {
    double max_error = 0, mean_error = 0;
    size_t pixels = 0;
};

// Compares GPU and reference on pixels away from polygon edges (by face, or by silhouette only).
Comparison compare(const ImageF& gpu, const PipelineReference& ref, const std::vector<uint8_t>& mask) {
    Comparison c;
    double sum = 0;
    for (int y = 0; y < gpu.height; ++y)
        for (int x = 0; x < gpu.width; ++x) {
            if (mask[size_t(y) * gpu.width + x]) continue;
            for (int k = 0; k < 3; ++k) {
                double e = std::abs(double(gpu.at(x, y)[k]) - double(ref.image.at(x, y)[k]));
                c.max_error = std::max(c.max_error, e);
                sum += e;
            }
            ++c.pixels;
        }
    c.mean_error = c.pixels ? sum / (3.0 * c.pixels) : 0;
    return c;
}

// Pixels next to the background (silhouettes): coverage differs there, not shading.
std::vector<uint8_t> silhouette_mask(const PipelineReference& ref) {
    int w = ref.image.width, h = ref.image.height;
    std::vector<uint8_t> mask(size_t(w) * h, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
                    if (ref.triangle[size_t(yy) * w + xx] == UINT32_MAX) mask[size_t(y) * w + x] = 1;
                }
    return mask;
}

// Renders `s` on the GPU and with the CPU twin; compares away from silhouettes.
Comparison gpu_against_twin(const Scene& s, const char* what) {
    auto r = test::make_renderer();
    if (!r) return {};
    auto gpu = r->render_float(s);
    EXPECT_TRUE(gpu.ok()) << (gpu.ok() ? "" : gpu.error().message);
    if (!gpu) return {};
    WorldMesh w = build_world(s);
    PipelineReference ref = render_pipeline_reference(s, w);
    Comparison c = compare(*gpu, ref, silhouette_mask(ref));
    std::printf("  %s: %zu pixels, max %.2e, mean %.2e\n", what, c.pixels, c.max_error, c.mean_error);
    EXPECT_EQ(r->validation_messages(), 0u);
    return c;
}

TEST(Render, PhongSphereMatchesReferenceAtInterpolatedPositionAndNormal) {
    Comparison c = gpu_against_twin(sphere_scene(Shading::phong), "phong");
    EXPECT_GT(c.pixels, 10000u);
    // Float interpolation and float lighting against double. Measured here: max 5.7e-6, mean
    // 7.7e-8. The bounds leave room for other CPUs' vector widths and for a pixel whose
    // interpolated position lands within float rounding of the spot's hard cutoff, yet stay 40x
    // below one 8-bit step (1/255 = 3.9e-3).
    EXPECT_LT(c.mean_error, 1e-6);
    EXPECT_LT(c.max_error, 1e-4);
}

TEST(Render, GouraudMatchesReferenceAtVertices) {
    Comparison c = gpu_against_twin(sphere_scene(Shading::gouraud), "gouraud");
    EXPECT_GT(c.pixels, 10000u);
    // Vertex colours agree to ~1e-6; interpolation weights in float add ~1e-6 more (measured:
    // max 2.2e-6, mean 9e-8).
    EXPECT_LT(c.mean_error, 1e-6);
    EXPECT_LT(c.max_error, 1e-4);
}

TEST(Render, FlatGivesEachFaceExactlyItsCentroidEvaluation) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = sphere_scene(Shading::flat, 12, 8);
    auto gpu = r->render_float(s);
    ASSERT_TRUE(gpu.ok()) << gpu.error().message;
    WorldMesh w = build_world(s);
    PipelineReference ref = render_pipeline_reference(s, w);
    std::vector<uint8_t> edges = face_edge_mask(ref, w);
    Comparison c = compare(*gpu, ref, edges);
    std::printf("  flat: %zu pixels, max %.2e\n", c.pixels, c.max_error);
    EXPECT_GT(c.pixels, 5000u);
    EXPECT_LT(c.max_error, 1e-5); // one float evaluation per polygon vs the same in double

    // One colour per polygon: every interior pixel of a face has the same bytes, quads included
    // (a quad's two triangles are not lit separately).
    std::map<uint32_t, std::array<float, 3>> colour_of_face;
    size_t quads_seen = 0;
    for (int y = 0; y < gpu->height; ++y)
        for (int x = 0; x < gpu->width; ++x) {
            if (edges[size_t(y) * gpu->width + x]) continue;
            uint32_t f = w.triangle_faces[ref.triangle[size_t(y) * gpu->width + x]];
            std::array<float, 3> px{gpu->at(x, y)[0], gpu->at(x, y)[1], gpu->at(x, y)[2]};
            auto [it, inserted] = colour_of_face.emplace(f, px);
            if (inserted && w.face_offsets[f + 1] - w.face_offsets[f] == 4) ++quads_seen;
            ASSERT_EQ(std::memcmp(it->second.data(), px.data(), sizeof px), 0)
                << "face " << f << " at " << x << "," << y;
        }
    EXPECT_GT(quads_seen, 10u);
}

TEST(Render, SameSceneTwiceGivesIdenticalBytes) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    for (Shading sh : {Shading::flat, Shading::gouraud, Shading::phong}) {
        Scene s = sphere_scene(sh);
        s.render.msaa = 4;
        auto a = r->render(s);
        ASSERT_TRUE(a.ok());
        auto b = r->render(s);
        ASSERT_TRUE(b.ok());
        EXPECT_EQ(a->rgba, b->rgba) << "shading " << int(sh);
    }
    // A second renderer (a new device) gives the same bytes too.
    auto r2 = test::make_renderer();
    ASSERT_TRUE(r2);
    Scene s = sphere_scene(Shading::phong);
    auto a = r->render(s), b = r2->render(s);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->rgba, b->rgba);
}

TEST(Render, OnlyTheVariantsInUseArePipelined) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = sphere_scene(Shading::phong);
    ASSERT_TRUE(r->render(s).ok());
    EXPECT_EQ(r->pipeline_count(), 1u);
    EXPECT_TRUE(r->stats().pipeline_created);
    ASSERT_TRUE(r->render(s).ok());
    EXPECT_EQ(r->pipeline_count(), 1u); // same key: cached
    EXPECT_FALSE(r->stats().pipeline_created);
    s.render.shading = Shading::gouraud;
    ASSERT_TRUE(r->render(s).ok());
    EXPECT_EQ(r->pipeline_count(), 2u);
}

// A 1-quad plane (normal +Y) under one white diffuse directional light travelling `light_dir`,
// seen from `eye`; no ambient, so a pixel shows exactly Kd * Id * max(N.L, 0).
Scene lit_plane(dvec3 eye, dvec3 up, dvec3 light_dir, double diffuse, int size) {
    Scene s;
    s.camera.eye = eye;
    s.camera.target = {0, 0, 0};
    s.camera.up = up;
    s.render.width = s.render.height = size;
    s.global_ambient = dvec3(0.0);
    Material m;
    m.ka = dvec3(0);
    m.kd = dvec3(1);
    s.materials.push_back(m);
    Object o;
    o.shape = PlaneShape{4, 1};
    s.objects.push_back(o);
    Light d;
    d.type = LightType::directional;
    d.direction = light_dir;
    d.diffuse = dvec3(diffuse);
    d.specular = dvec3(0);
    s.lights.push_back(d);
    return s;
}

TEST(Render, TwoSidedLightsBackFacesWithFlippedNormal) {
    // The plane seen from below, lit from below: one-sided it shows only ambient (N faces away),
    // two-sided it is lit with -N.
    Scene s = lit_plane({0, -3, 0.01}, {0, 0, -1}, {0, 1, 0}, 0.5, 32);
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    for (Shading sh : {Shading::flat, Shading::gouraud, Shading::phong}) {
        s.render.shading = sh;
        s.render.two_sided = false;
        auto one = r->render_float(s);
        s.render.two_sided = true;
        auto two = r->render_float(s);
        ASSERT_TRUE(one.ok() && two.ok());
        EXPECT_FLOAT_EQ(one->at(16, 16)[0], 0.0f) << int(sh);
        EXPECT_NEAR(two->at(16, 16)[0], 0.5f, 1e-6) << int(sh);
    }
}

TEST(Render, FrontFacesAreCounterClockwiseAsInGl) {
    // The plane from above with two-sided lighting: front faces use +N, so a light from above
    // lights it.
    Scene s = lit_plane({0, 3, 0.01}, {0, 1, 0}, {0, -1, 0}, 0.25, 16);
    s.render.two_sided = true;
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    auto img = r->render_float(s);
    ASSERT_TRUE(img.ok());
    EXPECT_NEAR(img->at(8, 8)[0], 0.25f, 1e-6);
}

TEST(Render, Msaa4ResolvesOnlyEdges) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = sphere_scene(Shading::flat, 12, 8);
    auto one = r->render_float(s);
    s.render.msaa = 4;
    auto four = r->render_float(s);
    ASSERT_TRUE(one.ok() && four.ok());
    WorldMesh w = build_world(s);
    PipelineReference ref = render_pipeline_reference(s, w);
    std::vector<uint8_t> edges = face_edge_mask(ref, w);
    size_t interior_diff = 0, edge_diff = 0;
    for (int y = 0; y < one->height; ++y)
        for (int x = 0; x < one->width; ++x) {
            bool differs = std::memcmp(one->at(x, y), four->at(x, y), 12) != 0;
            (edges[size_t(y) * one->width + x] ? edge_diff : interior_diff) += differs;
        }
    EXPECT_EQ(interior_diff, 0u); // flat faces: every sample of an interior pixel has the face's colour
    EXPECT_GT(edge_diff, 100u);   // and edges are antialiased
}

TEST(Render, CompatGlClampsGouraudVertexColoursBeforeInterpolation) {
    // A light bright enough to push vertex colours past 1: GL clamps each vertex, then
    // interpolates, so the interior of a triangle stays at most 1 where one vertex saturates.
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = sphere_scene(Shading::gouraud, 12, 6);
    s.lights[0].diffuse = dvec3(4.0);
    s.render.clamp_vertex_colors = true;
    auto gpu = r->render_float(s);
    ASSERT_TRUE(gpu.ok());
    WorldMesh w = build_world(s);
    PipelineReference clamped = render_pipeline_reference(s, w);
    s.render.clamp_vertex_colors = false;
    PipelineReference unclamped = render_pipeline_reference(s, w);
    Comparison c = compare(*gpu, clamped, silhouette_mask(clamped));
    Comparison other = compare(*gpu, unclamped, silhouette_mask(unclamped));
    std::printf("  gouraud, clamped vertices: max %.2e vs clamped reference, %.2e vs unclamped\n", c.max_error,
                other.max_error);
    EXPECT_LT(c.max_error, 1e-4);
    EXPECT_GT(other.max_error, 0.05); // the two rules differ visibly on this scene
}

TEST(Render, FlatProvokingConventionLightsEachTriangleAtItsLastVertex) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = sphere_scene(Shading::flat, 12, 8);
    s.render.flat_convention = FlatConvention::provoking;
    auto gpu = r->render_float(s);
    ASSERT_TRUE(gpu.ok());
    WorldMesh w = build_world(s);
    PipelineReference ref = render_pipeline_reference(s, w);
    // Edges between the two triangles of a quad differ under this convention: mask by triangle.
    std::vector<uint8_t> mask(ref.triangle.size(), 0);
    for (int y = 0; y < gpu->height; ++y)
        for (int x = 0; x < gpu->width; ++x)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    int xx = std::clamp(x + dx, 0, gpu->width - 1), yy = std::clamp(y + dy, 0, gpu->height - 1);
                    if (ref.triangle[size_t(yy) * gpu->width + xx] != ref.triangle[size_t(y) * gpu->width + x] ||
                        ref.triangle[size_t(y) * gpu->width + x] == UINT32_MAX)
                        mask[size_t(y) * gpu->width + x] = 1;
                }
    Comparison c = compare(*gpu, ref, mask);
    EXPECT_GT(c.pixels, 5000u);
    EXPECT_LT(c.max_error, 1e-5);
}

TEST(Render, SrgbOutputEncodesTheLinearColour) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = sphere_scene(Shading::phong);
    auto linear = r->render_float(s);
    s.render.srgb = true;
    auto encoded = r->render(s);
    ASSERT_TRUE(linear.ok() && encoded.ok());
    int checked = 0;
    for (int y = 0; y < s.render.height; y += 7)
        for (int x = 0; x < s.render.width; x += 7)
            for (int k = 0; k < 3; ++k) {
                double expected = srgb_encode(linear->at(x, y)[k]) * 255.0;
                EXPECT_NEAR(encoded->at(x, y)[k], expected, 0.6 + 1e-3 * expected) << x << "," << y;
                ++checked;
            }
    EXPECT_GT(checked, 1000);
}

// The output transform (shaders/output_transform.glsl) on the GPU against the twin's
// display_color, with a light bright enough to put the sphere's highlight far above 1.
TEST(Render, ExposureAndToneMapMatchTheTwinInPhongAndGouraud) {
    for (ToneMap op : {ToneMap::none, ToneMap::khr_pbr_neutral, ToneMap::aces})
        for (Shading sh : {Shading::phong, Shading::gouraud}) {
            Scene s = sphere_scene(sh);
            s.lights[0].diffuse = s.lights[0].specular = dvec3(3.0);
            s.render.exposure = 0.5;
            s.render.tone_map = op;
            const std::string what = std::string(tone_map_name(op)) + " " + shading_name(sh);
            Comparison c = gpu_against_twin(s, what.c_str());
            EXPECT_GT(c.pixels, 10000u) << what;
            // As the untransformed modes above: the operators are smooth, and their float
            // evaluation is within 1e-5 of double (ToneMapGpu).
            EXPECT_LT(c.mean_error, 2e-6) << what;
            EXPECT_LT(c.max_error, 2e-4) << what;
        }
}

TEST(Render, HdrKeepsValuesAboveOneThatTheFloatRenderClamps) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = sphere_scene(Shading::phong);
    s.lights[0].diffuse = s.lights[0].specular = dvec3(5.0);
    auto clamped = r->render_float(s);
    ASSERT_TRUE(clamped.ok()) << clamped.error().message;
    auto hdr = r->render_hdr(s);
    ASSERT_TRUE(hdr.ok()) << hdr.error().message;
    float peak = 0;
    size_t above = 0;
    for (int y = 0; y < s.render.height; ++y)
        for (int x = 0; x < s.render.width; ++x)
            for (int k = 0; k < 3; ++k) {
                const float h = hdr->at(x, y)[k], c = clamped->at(x, y)[k];
                peak = std::max(peak, h);
                above += h > 1.0f;
                ASSERT_EQ(std::min(h, 1.0f), c) << x << "," << y; // the same render, less the clamp
            }
    EXPECT_GT(peak, 3.0f);
    EXPECT_GT(above, 1000u);
    // A tone map brings HDR back into [0,1] by itself.
    s.render.tone_map = ToneMap::khr_pbr_neutral;
    auto mapped = r->render_hdr(s);
    ASSERT_TRUE(mapped.ok()) << mapped.error().message;
    float mapped_peak = 0;
    for (float v : mapped->rgba) mapped_peak = std::max(mapped_peak, v);
    EXPECT_LE(mapped_peak, 1.0f);
    EXPECT_GT(mapped_peak, 0.9f);
    EXPECT_EQ(r->validation_messages(), 0u);
}

// 0 EV and none must leave the 8-bit image exactly as the plain clamp made it: the same variant.
TEST(Render, DefaultOutputTransformKeepsEightBitBytes) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = sphere_scene(Shading::phong);
    auto a = r->render(s);
    ASSERT_TRUE(a.ok());
    s.render.exposure = 0.0;
    s.render.tone_map = ToneMap::none;
    const size_t pipelines = r->pipeline_count();
    auto b = r->render(s);
    ASSERT_TRUE(b.ok());
    EXPECT_EQ(r->pipeline_count(), pipelines);
    EXPECT_EQ(a->rgba, b->rgba);
    s.render.exposure = 1e-3; // any other exposure is another pipeline
    auto c = r->render(s);
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(r->pipeline_count(), pipelines + 1);
}

} // namespace
} // namespace glint
