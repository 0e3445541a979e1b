// Orthographic cameras: the rays and the projection agree, the lighting uses the infinite viewer
// (the eye is at infinity), and the GPU, its CPU twin and the ground truth draw the same image.
#include "render/frame_data.h"
#include "scene/camera.h"
#include "scene/world.h"
#include "test_util.h"
#include "truth/ground_truth.h"
#include "truth/pipeline_reference.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace glint {
namespace {

Camera ortho_camera() {
    Camera c;
    c.projection = Projection::orthographic;
    c.eye = {1.5, 2.0, 4.0};
    c.target = {0, 0, 0};
    c.ymag = 1.4;
    c.near_plane = 0;
    c.far_plane = 20;
    return c;
}

// A rotated cube and a floor (planar faces: the exact surfaces are the drawn ones, so the truth
// and the GPU agree away from edges), lit by a point light close by, so that a local viewer would
// change the highlights visibly.
Scene ortho_scene(Shading shading) {
    Scene s;
    s.camera = ortho_camera();
    s.render.width = 160;
    s.render.height = 120;
    s.render.shading = shading;
    s.render.viewer = Viewer::local; // asked for; an orthographic camera uses the infinite viewer
    s.render.background = {0.1, 0.1, 0.1};
    s.global_ambient = dvec3(0.1);
    Material m;
    m.ka = {0.2, 0.05, 0.05};
    m.kd = {0.7, 0.3, 0.2};
    m.ks = dvec3(0.8);
    m.shininess = 20;
    s.materials.push_back(m);
    Object cube;
    cube.shape = CubeShape{1.2, 4};
    cube.transform = glm::rotate(dmat4(1.0), 0.5, dvec3(0, 1, 0));
    s.objects.push_back(cube);
    Object floor;
    floor.shape = PlaneShape{};
    floor.transform = glm::scale(glm::translate(dmat4(1.0), dvec3(0, -0.6, 0)), dvec3(4));
    s.objects.push_back(floor);
    Light point;
    point.type = LightType::point;
    point.position = {1.0, 1.5, 1.5};
    point.attenuation = {1, 0, 0.05};
    s.lights.push_back(point);
    return s;
}

double max_difference(const ImageF& a, const ImageF& b, const std::vector<uint8_t>& mask, size_t* pixels) {
    double m = 0;
    *pixels = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (mask[size_t(y) * a.width + x]) continue;
            for (int k = 0; k < 3; ++k) m = std::max(m, std::abs(double(a.at(x, y)[k]) - double(b.at(x, y)[k])));
            ++*pixels;
        }
    return m;
}

TEST(OrthographicCamera, PixelRaysAreParallelAndSpanTheView) {
    Camera c = ortho_camera();
    c.near_plane = 0.5;
    const dvec3 forward = glm::normalize(c.target - c.eye);
    const dvec3 right = glm::normalize(glm::cross(forward, c.up));
    const dvec3 up = glm::cross(right, forward);
    const int w = 200, h = 100; // aspect 2: half-width 2 ymag
    for (auto [x, y] : {std::pair{0.0, 0.0}, std::pair{200.0, 100.0}, std::pair{50.5, 75.25}}) {
        Ray r = pixel_ray(c, w, h, x, y);
        EXPECT_NEAR(glm::length(r.direction - forward), 0, 1e-15);
        dvec3 d = r.origin - c.eye;
        EXPECT_NEAR(glm::dot(d, forward), 0.5, 1e-12);                        // on the near plane
        EXPECT_NEAR(glm::dot(d, right), (2 * x / w - 1) * 2 * c.ymag, 1e-12); // xmag 0: ymag x aspect
        EXPECT_NEAR(glm::dot(d, up), (1 - 2 * y / h) * c.ymag, 1e-12);
    }
    c.xmag = 0.5; // given: the view is 1 wide whatever the image
    EXPECT_NEAR(glm::dot(pixel_ray(c, w, h, 0, 50).origin - c.eye, right), -0.5, 1e-12);
}

// The rasterizer's projection sends every point of a pixel's ray to that pixel's centre.
TEST(OrthographicCamera, ProjectionSendsEachRayToItsPixelCentre) {
    Scene s;
    s.camera = ortho_camera();
    s.render.width = 64;
    s.render.height = 48;
    const dmat4 vp = view_projection(s);
    for (double x : {0.5, 10.5, 63.5})
        for (double y : {0.5, 30.5, 47.5}) {
            Ray r = pixel_ray(s.camera, 64, 48, x, y);
            for (double t : {0.0, 3.0, 19.0}) {
                glm::dvec4 c = vp * glm::dvec4(r.origin + t * r.direction, 1.0);
                EXPECT_NEAR(c.w, 1.0, 1e-12);
                EXPECT_NEAR((c.x / c.w * 0.5 + 0.5) * 64, x, 1e-9);
                EXPECT_NEAR((c.y / c.w * 0.5 + 0.5) * 48, y, 1e-9); // Vulkan's y points down
                EXPECT_NEAR(c.z / c.w, t / 20.0, 1e-12);            // depth: near 0 .. far 1
            }
        }
}

TEST(OrthographicCamera, AlwaysLightsWithTheInfiniteViewer) {
    Scene s = ortho_scene(Shading::phong);
    EXPECT_EQ(effective_viewer(s.camera, Viewer::local), Viewer::infinite);
    Camera p = s.camera;
    p.projection = Projection::perspective;
    EXPECT_EQ(effective_viewer(p, Viewer::local), Viewer::local);

    // The twin draws the same bytes for either request; a perspective camera's do differ (so the
    // scene is one where the viewer shows).
    Scene inf = s;
    inf.render.viewer = Viewer::infinite;
    WorldMesh w = build_world(s);
    PipelineReference local_ref = render_pipeline_reference(s, w), inf_ref = render_pipeline_reference(inf, w);
    EXPECT_EQ(local_ref.image.rgba, inf_ref.image.rgba);
    Scene ps = s, pi = inf;
    ps.camera.projection = pi.camera.projection = Projection::perspective;
    ps.camera.fov_y_deg = pi.camera.fov_y_deg = 40;
    EXPECT_NE(render_pipeline_reference(ps, w).image.rgba, render_pipeline_reference(pi, w).image.rgba);
}

TEST(Orthographic, GpuTwinAndTruthAgree) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    for (Shading shading : {Shading::phong, Shading::gouraud, Shading::flat}) {
        Scene s = ortho_scene(shading);
        auto gpu = r->render_float(s);
        ASSERT_TRUE(gpu.ok()) << gpu.error().message;
        WorldMesh w = build_world(s);
        PipelineReference twin = render_pipeline_reference(s, w);
        std::vector<uint8_t> edges = face_edge_mask(twin, w);
        size_t pixels = 0;
        double e = max_difference(*gpu, twin.image, edges, &pixels);
        std::printf("  shading %d: GPU vs twin on %zu pixels, max %.2e\n", int(shading), pixels, e);
        EXPECT_GT(pixels, 8000u);
        EXPECT_LT(e, 1e-4); // float against double, as tests/render_test.cpp measures for perspective
        if (shading == Shading::phong) {
            // Phong on planar faces is the exact model at each pixel: the truth's value.
            GroundTruth truth = render_ground_truth(s);
            double t = max_difference(*gpu, truth.image, edges, &pixels);
            std::printf("  phong: GPU vs truth on %zu pixels, max %.2e\n", pixels, t);
            EXPECT_LT(t, 1e-4);
        }
    }
    EXPECT_EQ(r->validation_messages(), 0u);
}

// Light tiles project triangle boxes with the orthographic matrix: culling stays byte-identical.
TEST(Orthographic, LightCullingKeepsTheBytes) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = ortho_scene(Shading::phong);
    s.render.width = s.render.height = 192;
    s.objects[1].shape = PlaneShape{2, 32}; // small floor triangles, so that cones can miss tiles
    for (int i = 0; i < 6; ++i) {
        Light spot;
        spot.type = LightType::spot;
        spot.position = {-1.5 + 0.6 * i, 1.2, 0.8};
        spot.direction = {0, -1, 0};
        spot.cutoff_deg = 12;
        spot.diffuse = dvec3(0.3);
        s.lights.push_back(spot);
    }
    auto culled = r->render(s);
    ASSERT_TRUE(culled.ok()) << culled.error().message;
    EXPECT_GT(r->stats().light_rects, 1u) << "the spots' cones should leave tiles without them";
    s.render.light_culling = false;
    auto all = r->render(s);
    ASSERT_TRUE(all.ok()) << all.error().message;
    EXPECT_EQ(culled->rgba, all->rgba);
    EXPECT_EQ(r->validation_messages(), 0u);
}

} // namespace
} // namespace glint
