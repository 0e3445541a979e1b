// The accuracy target for shadows: with default settings, glint's shadowed Phong image is
// within 1/255 mean of the exact ray-traced shadow reference (the ground truth, with shadow
// rays), with no more than 1.5% of pixels off by more than 8/255, on a sphere over a floor with a
// point, a spot and a directional light casting, and on a 3x3 area light. Silhouette pixels are
// left out (coverage, not shading: a rasteriser without MSAA and a ray through the pixel centre
// disagree there with or without shadows); the same numbers without shadows are printed as the
// baseline, so what the maps add is visible.
#include "scene/area_light.h"
#include "shadow_charts.h"
#include "test_util.h"
#include "truth/ground_truth.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace glint {
namespace {

using test::make_renderer;

Scene sphere_and_floor() {
    Scene s;
    s.camera.eye = {0, 3.2, 6};
    s.camera.target = {0, 0.6, 0};
    s.camera.fov_y_deg = 45;
    s.render.width = s.render.height = 320;
    s.global_ambient = dvec3(0.08);
    Material floor_material;
    floor_material.ka = floor_material.kd = dvec3(0.7);
    floor_material.ks = dvec3(0.0);
    Material red;
    red.ka = red.kd = {0.8, 0.2, 0.2};
    red.ks = dvec3(0.5);
    red.shininess = 40;
    s.materials = {floor_material, red};
    Object floor;
    floor.shape = PlaneShape{10, 1};
    floor.material = 0;
    Object sphere;
    sphere.shape = SphereShape{0.7, 96, 48};
    sphere.transform = glm::translate(dmat4(1.0), dvec3(0, 1.1, 0));
    sphere.material = 1;
    s.objects = {floor, sphere};
    return s;
}

Scene three_lights() {
    Scene s = sphere_and_floor();
    Light point;
    point.type = LightType::point;
    point.position = {-2.5, 3.5, 1.0};
    point.ambient = dvec3(0.0);
    point.diffuse = point.specular = dvec3(0.35);
    Light spot;
    spot.type = LightType::spot;
    spot.position = {2.0, 4.0, 2.0};
    spot.direction = glm::normalize(dvec3(-2.0, -3.0, -2.0));
    spot.cutoff_deg = 35;
    spot.exponent = 2;
    spot.ambient = dvec3(0.0);
    spot.diffuse = spot.specular = dvec3(0.35);
    Light sun;
    sun.type = LightType::directional;
    sun.direction = glm::normalize(dvec3(0.4, -1.0, -0.6));
    sun.ambient = dvec3(0.0);
    sun.diffuse = sun.specular = dvec3(0.3);
    s.lights = {point, spot, sun};
    return s;
}

Light panel() {
    Light a;
    a.type = LightType::area;
    a.center = {0.8, 3.5, 0.8};
    a.u = {1.2, 0, 0};
    a.v = {0, 0, 1.2};
    a.samples_u = a.samples_v = 3;
    a.ambient = dvec3(0.0);
    a.diffuse = a.specular = dvec3(0.9);
    return a;
}

// The 3x3 area light as its nine point samples: the exact reference of the model the renderer
// draws (the integrated light is the N -> infinity limit, printed beside it).
Scene nine_points(const Scene& with_panel) {
    Scene s = with_panel;
    const Light a = s.lights[0];
    s.lights.clear();
    for (dvec3 p : area_light_samples(a)) {
        Light l;
        l.type = LightType::point;
        l.position = p;
        l.ambient = a.ambient / 9.0;
        l.diffuse = a.diffuse / 9.0;
        l.specular = a.specular / 9.0;
        l.attenuation = a.attenuation;
        l.shadows = a.shadows;
        s.lights.push_back(l);
    }
    return s;
}

struct Error {
    double mean = 0;  // in 1/255
    double over8 = 0; // share of compared pixels off by more than 8/255
    size_t pixels = 0;
};

Error compare(const Image8& gpu, const GroundTruth& truth) {
    std::vector<uint8_t> edges = silhouette_mask(truth.object, gpu.width, gpu.height);
    Error e;
    double sum = 0;
    size_t over = 0;
    for (int y = 0; y < gpu.height; ++y)
        for (int x = 0; x < gpu.width; ++x) {
            if (edges[size_t(y) * gpu.width + x]) continue;
            double worst = 0;
            for (int k = 0; k < 3; ++k)
                worst = std::max(worst, std::abs(double(gpu.at(x, y)[k]) - 255.0 * double(truth.image.at(x, y)[k])));
            sum += worst;
            over += worst > 8.0;
            ++e.pixels;
        }
    e.mean = sum / double(e.pixels);
    e.over8 = double(over) / double(e.pixels);
    return e;
}

Error measure(const Scene& s, const Scene& reference, const char* what) {
    auto r = make_renderer();
    auto img = r->render(s);
    EXPECT_TRUE(img);
    EXPECT_EQ(r->validation_messages(), 0u);
    GroundTruth t = render_ground_truth(reference);
    Error e = compare(*img, t);
    std::printf("  %-34s mean %.3f/255, %.2f%% of %zu pixels over 8/255 (truth %.0f ms, %zu unconverged)\n", what,
                e.mean, 100 * e.over8, e.pixels, t.stats.ms, t.stats.unconverged);
    return e;
}

TEST(ShadowAccuracy, PointSpotAndDirectionalShadowsMeetTheTargetAtTheDefaults) {
    Scene plain = three_lights();
    measure(plain, plain, "no shadows (baseline)");
    Scene s = three_lights();
    s.render.shadows.all = true;
    Error e = measure(s, s, "shadows, defaults (pcf, 1024)");
    EXPECT_LE(e.mean, 1.0);
    EXPECT_LE(e.over8, 0.015);
    for (ShadowFilter f : {ShadowFilter::none, ShadowFilter::smooth}) {
        Scene v = s;
        v.render.shadows.filter = f;
        measure(v, v, f == ShadowFilter::none ? "shadows, filter none" : "shadows, filter smooth");
    }
}

TEST(ShadowAccuracy, AThreeByThreeAreaLightMeetsTheTargetAgainstItsNineExactShadows) {
    Scene s = sphere_and_floor();
    s.lights = {panel()};
    measure(s, s, "3x3 area, no shadows (baseline)");
    s.render.shadows.all = true;
    Error e = measure(s, nine_points(s), "3x3 area per sample vs 9 exact");
    EXPECT_LE(e.mean, 1.0);
    EXPECT_LE(e.over8, 0.015);
    // Against the integrated light: the banding of nine hard shadows in the penumbra.
    measure(s, s, "3x3 area per sample vs integral");
    Scene shared = s;
    shared.render.shadows.area = AreaShadows::shared;
    measure(shared, nine_points(shared), "3x3 area shared vs 9 exact");
}

// Banding: an area light of n x n samples, each casting its own hard shadow, bands its penumbra
// into n^2 steps; against the integrated light (the truth: visibility inside the integral) the
// error falls as n grows. A grid's steps are 1/n of the penumbra wide, so the error falls about
// as 1/n (first order in samples per axis).
TEST(ShadowAccuracy, AreaLightBandingFallsWithTheSampleCount) {
    Scene s = sphere_and_floor();
    s.render.width = s.render.height = 128;
    s.lights = {panel()};
    s.render.shadows.all = true;
    GroundTruth truth = render_ground_truth(s);
    std::printf("banding: samples per axis -> error against the integrated area light (per sample, pcf)\n");
    auto r = make_renderer();
    const int counts[5] = {1, 2, 3, 4, 8};
    double mean[5];
    for (int i = 0; i < 5; ++i) {
        Scene v = s;
        v.lights[0].samples_u = v.lights[0].samples_v = counts[i];
        auto img = r->render(v);
        ASSERT_TRUE(img);
        Error e = compare(*img, truth);
        mean[i] = e.mean;
        std::printf("  %d -> mean %.3f/255, %.2f%% over 8/255\n", counts[i], e.mean, 100 * e.over8);
    }
    Chart chart{"Area light banding against samples per axis", "samples per axis",
                "mean error against the integrated light (1/255)"};
    chart.series = {"per-sample shadow maps"};
    chart.highlight_name = "";
    chart.join_series = true;
    for (int i = 0; i < 5; ++i) chart.points.push_back({double(counts[i]), mean[i], 0, "", false});
    test::write_chart_if_asked("area_banding_vs_samples", chart);
    const double order = std::log(mean[1] / mean[4]) / std::log(8.0 / 2.0);
    std::printf("  order (2 -> 8 per axis): %.2f\n", order);
    for (int i = 1; i < 5; ++i) EXPECT_LT(mean[i], mean[i - 1]);
    EXPECT_GT(order, 0.5);
    EXPECT_EQ(r->validation_messages(), 0u);
}

} // namespace
} // namespace glint
