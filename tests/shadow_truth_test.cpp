// Shadows in the ground truth (exact shadow rays, the area light's visibility inside its adaptive
// integral) and in the CPU twin (shadow maps emulated texel by texel), held against answers worked
// out by hand: a shadow's radius from the occluder's and the light's geometry, an occluded fraction
// of a light from symmetry, an integral of an indicator from the area it covers. No Vulkan.
#include "accuracy/error_model.h"
#include "model/punctual.h"
#include "model/shadow_maps.h"
#include "model/tone_map.h"
#include "scene/camera.h"
#include "scene/world.h"
#include "test_util.h"
#include "truth/adaptive_quadrature.h"
#include "truth/ground_truth.h"
#include "truth/pipeline_reference.h"
#include "truth/shadow_emulation.h"
#include "truth/shadow_rays.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace glint {
namespace {

constexpr double kRadius = 0.5;                        // the occluding sphere's
constexpr double kAmbientOnly = 0.3 * 0.1 + 0.3 * 0.2; // ka Ia_global + ka La on the floor
constexpr double kFloorLit = kAmbientOnly + 0.6;       // + kd Ld (N.L = 1): a light straight down

// A sphere of radius kRadius centred at height `height` over a 6 x 6 floor at y = 0, seen
// obliquely; the floor's material is grey with ka 0.3, kd 0.6 and no specular term.
Scene sphere_over_floor(double height, Light light) {
    Scene s;
    s.camera.eye = {0, 3.5, 4.5};
    s.camera.target = {0, 0.2, 0};
    s.camera.fov_y_deg = 45;
    s.render.width = 160;
    s.render.height = 120;
    s.render.shading = Shading::phong;
    s.global_ambient = dvec3(0.1);
    Material floor;
    floor.ka = dvec3(0.3);
    floor.kd = dvec3(0.6);
    floor.ks = dvec3(0.0);
    s.materials.push_back(floor);
    Object sphere;
    sphere.shape = SphereShape{kRadius, 64, 32};
    sphere.transform = glm::translate(dmat4(1.0), dvec3(0, height, 0));
    s.objects.push_back(sphere);
    Object plane;
    plane.shape = PlaneShape{1.0, 1};
    plane.transform = glm::scale(dmat4(1.0), dvec3(6.0));
    s.objects.push_back(plane);
    light.ambient = dvec3(0.2);
    light.diffuse = dvec3(1.0);
    light.specular = dvec3(0.0);
    light.shadows = true;
    s.lights.push_back(light);
    return s;
}

Light directional_down() {
    Light l;
    l.type = LightType::directional;
    l.direction = {0, -1, 0};
    return l;
}

Light point_at(dvec3 p) {
    Light l;
    l.type = LightType::point;
    l.position = p;
    return l;
}

// Where the camera ray through pixel (x, y) meets the floor's plane y = 0.
dvec3 floor_point(const Scene& s, int x, int y) {
    Ray r = pixel_ray(s.camera, s.render.width, s.render.height, x + 0.5, y + 0.5);
    return r.origin + (-r.origin.y / r.direction.y) * r.direction;
}

double horizontal(dvec3 p) { return std::hypot(p.x, p.z); }

// Checks every floor pixel of the truth: inside the disk of `shadow_radius` about the axis (away
// from its edge by `margin`) the light adds its ambient term alone, outside it adds more.
void expect_disk_shadow(const Scene& s, double shadow_radius, bool lit_is_uniform) {
    GroundTruth t = render_ground_truth(s);
    const double dark = display_color(dvec3(kAmbientOnly), s.render).x;
    const double lit = display_color(dvec3(kFloorLit), s.render).x;
    size_t inside = 0, outside = 0;
    for (int y = 0; y < s.render.height; ++y)
        for (int x = 0; x < s.render.width; ++x) {
            if (t.object[size_t(y) * s.render.width + x] != 1u) continue;
            const double d = horizontal(floor_point(s, x, y)), c = t.image.at(x, y)[0];
            if (d < shadow_radius - 1e-6) {
                ++inside;
                EXPECT_NEAR(c, dark, 1e-6) << "pixel " << x << "," << y << " at distance " << d;
            } else if (d > shadow_radius + 1e-6) {
                ++outside;
                if (lit_is_uniform)
                    EXPECT_NEAR(c, lit, 1e-6) << "pixel " << x << "," << y << " at distance " << d;
                else
                    EXPECT_GT(c, dark + 0.05) << "pixel " << x << "," << y << " at distance " << d;
            }
        }
    std::printf("  shadow radius %.4f: %zu floor pixels inside, %zu outside\n", shadow_radius, inside, outside);
    EXPECT_GT(inside, 200u);
    EXPECT_GT(outside, 2000u);
}

TEST(ShadowTruth, DirectionalLightStraightDownShadowsTheSpheresDisk) {
    expect_disk_shadow(sphere_over_floor(1.0, directional_down()), kRadius, true);
}

TEST(ShadowTruth, PointLightShadowRadiusFollowsSimilarTriangles) {
    // The cone from the light tangent to the sphere: sin(half-angle) = r / (H - h), so the floor
    // (H below the light) holds a disk of radius H tan(half-angle).
    const double H = 3.0, h = 1.5;
    const double R = H * kRadius / std::sqrt((H - h) * (H - h) - kRadius * kRadius);
    expect_disk_shadow(sphere_over_floor(h, point_at({0, H, 0})), R, false);
}

TEST(ShadowTruth, LightsThatCastNothingLeaveTheTruthByteForByte) {
    // A lone sphere can occlude no light where it faces one: with every light casting, the truth is
    // the shadowless one to the byte (no self-shadowing from the ray offset).
    Scene s = sphere_over_floor(1.0, directional_down());
    s.objects.pop_back();
    s.lights.push_back(point_at({1.5, 2.0, 1.0}));
    Light spot = point_at({-1.5, 2.5, 1.0});
    spot.type = LightType::spot;
    spot.direction = glm::normalize(dvec3(1.5, -1.5, -1.0));
    spot.cutoff_deg = 30;
    s.lights.push_back(spot);
    for (Light& l : s.lights) l.shadows = false;
    Scene casting = s;
    casting.render.shadows.all = true;
    ASSERT_TRUE(scene_has_shadows(casting));
    EXPECT_EQ(render_ground_truth(s).image.rgba, render_ground_truth(casting).image.rgba);
}

TEST(ShadowTruth, ShadowSettingsWithoutACastingLightChangeNoByte) {
    Scene s = sphere_over_floor(1.0, directional_down());
    s.lights[0].shadows = false;
    Scene tuned = s;
    tuned.render.shadows.resolution = 64;
    tuned.render.shadows.bias = 7;
    tuned.render.shadows.filter = ShadowFilter::none;
    tuned.render.shadows.area = AreaShadows::shared;
    ASSERT_FALSE(scene_has_shadows(tuned));
    EXPECT_EQ(render_ground_truth(s).image.rgba, render_ground_truth(tuned).image.rgba);
    WorldMesh w = build_world(s);
    EXPECT_EQ(render_pipeline_reference(s, w).image.rgba, render_pipeline_reference(tuned, w).image.rgba);
}

TEST(ShadowTruth, AdaptiveQuadratureIntegratesADiskIndicatorToItsTolerance) {
    // The indicator of a disk of radius 0.2 inside the unit square integrates to its area.
    auto f = [](double s, double t) {
        return dvec3((s - 0.31) * (s - 0.31) + (t - 0.47) * (t - 0.47) < 0.04 ? 1.0 : 0.0);
    };
    const double exact = std::numbers::pi * 0.04;
    for (double tol : {1e-2, 1e-3, 1e-4}) {
        AdaptiveResult r = adaptive_integrate(2, f, tol, 1u << 20);
        std::printf("  tolerance %.0e: %zu cells, %zu evaluations, error %.2e (estimate %.2e)\n", tol, r.cells,
                    r.evaluations, std::abs(r.value.x - exact), r.error);
        EXPECT_TRUE(r.converged);
        EXPECT_LE(std::abs(r.value.x - exact), tol);
    }
    // A smooth integrand needs no refinement: x^2 y is exact for the 3-point rule.
    AdaptiveResult smooth = adaptive_integrate(
        2, [](double s, double t) { return dvec3(s * s * t); }, 1e-12, 64);
    EXPECT_NEAR(smooth.value.x, 1.0 / 6.0, 1e-15);
    EXPECT_EQ(smooth.cells, 1u); // the root, never split
    // 1D: a step at 1/3.
    AdaptiveResult step = adaptive_integrate(
        1, [](double s, double) { return dvec3(s < 1.0 / 3.0); }, 1e-6, 4096);
    EXPECT_TRUE(step.converged);
    EXPECT_NEAR(step.value.x, 1.0 / 3.0, 1e-6);
}

// A 0.7 x 0.7 rect light at height 2, turned by 0.3 rad about the vertical (so the shadow's edge
// crosses the parameter square's cells at no rule's nodes), over the floor, and a horizontal
// plate at height 1 covering x < 0.
Scene half_occluded_area_light() {
    Light area;
    area.type = LightType::area;
    area.area_shape = AreaShape::rect;
    area.center = {0, 2, 0};
    area.u = 0.7 * dvec3(std::cos(0.3), 0, std::sin(0.3));
    area.v = 0.7 * dvec3(-std::sin(0.3), 0, std::cos(0.3));
    area.samples_u = area.samples_v = 3;
    Scene s = sphere_over_floor(1.0, area);
    s.lights[0].ambient = dvec3(0.0);
    s.objects[0].shape = PlaneShape{1.0, 1};
    s.objects[0].transform = glm::scale(glm::translate(dmat4(1.0), dvec3(-2, 1, 0)), dvec3(4.0));
    return s;
}

TEST(ShadowTruth, PlateCoveringHalfTheAreaLightHalvesItsLight) {
    // From Q = (0, 0, 0) the plate hides exactly the light's points with x < 0: half its parameter
    // square, cut by a line through its centre. Turning the light half a turn about its centre maps
    // that half onto the other and leaves the diffuse term at Q as it is, so Q gets half the light.
    Scene shadowed = half_occluded_area_light(), open = shadowed;
    open.lights[0].shadows = false;
    const Ray ray{{3, 0.5, 0}, glm::normalize(dvec3(-3, -0.5, 0))};
    TruthSampler with(shadowed), without(open);
    SurfaceHit h = with.hit(ray);
    ASSERT_TRUE(h.hit());
    ASSERT_NEAR(glm::length(h.position), 0.0, 1e-9);
    const dvec3 full = without.area_integral(0, ray, h), half = with.area_integral(0, ray, h);
    std::printf("  unoccluded %.6f, half occluded %.6f (%zu evaluations)\n", full.x, half.x, with.shadow_evaluations());
    EXPECT_GT(full.x, 0.05);
    EXPECT_NEAR(half.x, 0.5 * full.x, TruthOptions{}.shadow_tolerance);
    EXPECT_EQ(with.unconverged(), 0u);
    EXPECT_EQ(with.shadow_integrals(), 1u);
}

TEST(ShadowTruth, AreaIntegralInAPenumbraConvergesToItsTolerance) {
    // A sphere's curved shadow edge across the light, at floor points in the penumbra: the default
    // tolerance against a 100x finer integral.
    Scene s = half_occluded_area_light();
    s.objects[0].shape = SphereShape{0.4, 64, 32};
    s.objects[0].transform = glm::translate(dmat4(1.0), dvec3(0, 1, 0));
    TruthOptions fine;
    fine.shadow_tolerance = TruthOptions{}.shadow_tolerance / 100;
    fine.max_shadow_cells = 1u << 20;
    TruthSampler coarse(s), reference(s, fine);
    for (double x : {0.6, 0.8, 1.0}) {
        const dvec3 Q{x, 0, 0.1};
        const Ray ray{Q + dvec3(0, 3, 3), glm::normalize(dvec3(0, -3, -3))};
        SurfaceHit h = coarse.hit(ray);
        ASSERT_TRUE(h.hit());
        ASSERT_EQ(h.object, 1u);
        const double a = coarse.area_integral(0, ray, h).x, b = reference.area_integral(0, ray, h).x;
        std::printf("  Q.x %.2f: %.7f against %.7f\n", x, a, b);
        EXPECT_NEAR(a, b, TruthOptions{}.shadow_tolerance);
    }
    std::printf("  default: %zu evaluations, most cells %zu; finer: %zu evaluations, most cells %zu\n",
                coarse.shadow_evaluations(), coarse.most_cells(), reference.shadow_evaluations(),
                reference.most_cells());
    EXPECT_EQ(coarse.unconverged(), 0u);
    EXPECT_GT(coarse.most_cells(), 4u); // the edge made it refine
}

// The twin's shadow maps for a scene and the exact rays they stand for.
struct Maps {
    Scene scene;
    WorldMesh world;
    std::vector<PunctualLight> lights;
    std::unique_ptr<ShadowEmulation> emulation;
    explicit Maps(Scene s) : scene(std::move(s)), world(build_world(scene)) {
        lights = punctual_lights(scene.lights, scene.render.area_samples);
        emulation = std::make_unique<ShadowEmulation>(plan_frame_shadows(scene, lights, world.positions), world);
    }
};

TEST(ShadowEmulation, AgreesWithTheExactRayAwayFromTheEdgeAndCastsOnlyWhatItReads) {
    for (const Light& light : {directional_down(), point_at({0.3, 3.0, 0.2})}) {
        Maps m(sphere_over_floor(1.0, light));
        ExactScene exact(m.scene);
        const ShadowPlan& plan = m.emulation->plan();
        ASSERT_EQ(plan.casters.size(), 1u);
        const ShadowLayer& layer = plan.layers.at(uint32_t(plan.casters[0].first_layer));
        size_t checked = 0, shadowed = 0;
        for (double x = -2.5; x <= 2.5; x += 0.05)
            for (double z = -2.5; z <= 2.5; z += 0.25) {
                const dvec3 P{x, 0, z}, N{0, 1, 0}, L = light_vector(m.lights[0], P, N);
                // Far from the exact edge: where the ray toward the light passes the sphere by
                // more than 5 texels of the map (at the sphere's depth) either way.
                const dvec3 c = dvec3(0, 1, 0) - P;
                const double along = glm::dot(c, L), miss = glm::length(c - along * L);
                const double texel =
                    layer.texel_scale * (layer.orthographic ? 1.0 : glm::length(m.lights[0].position - dvec3(0, 1, 0)));
                if (std::abs(miss - kRadius) < 5 * texel) continue;
                const double exact_v = light_reaches(exact, m.lights[0], P, N) ? 1.0 : 0.0;
                EXPECT_EQ((*m.emulation)(0, P, N, L), exact_v) << "at " << x << ", " << z;
                ++checked;
                shadowed += exact_v == 0.0;
            }
        EXPECT_GT(shadowed, 20u);
        EXPECT_GT(checked, 1500u);
        // Lazy: a few thousand lookups cast a small part of the 1024^2 layers.
        const double all = double(plan.layers.size()) * plan.settings.resolution * plan.settings.resolution;
        std::printf("  %s: %zu texels cast of %.0f\n", plan.layers.size() == 1 ? "directional" : "point cube",
                    m.emulation->texels_cast(), all);
        EXPECT_LT(double(m.emulation->texels_cast()), 0.2 * all);
    }
}

TEST(ShadowEmulation, UnfilteredEdgeSitsWithinOneTexelOfTheExactEdge) {
    for (int res : {64, 256, 1024}) {
        Scene s = sphere_over_floor(1.0, directional_down());
        s.render.shadows.filter = ShadowFilter::none;
        s.render.shadows.resolution = res;
        Maps m(s);
        const ShadowLayer& layer = m.emulation->plan().layers.at(0);
        const double texel = layer.texel_scale; // on the floor too: the light is straight down
        // Walk out from the axis in many directions; the last shadowed point is the map's edge.
        double worst = 0;
        for (int k = 0; k < 32; ++k) {
            const double phi = 2 * std::numbers::pi * (k + 0.37) / 32;
            const dvec3 dir{std::cos(phi), 0, std::sin(phi)};
            double edge = 0;
            for (double d = 0; d < 2 * kRadius; d += texel / 64)
                if ((*m.emulation)(0, d * dir, {0, 1, 0}, {0, 1, 0}) == 0.0) edge = d;
            worst = std::max(worst, std::abs(edge - kRadius));
        }
        std::printf("  resolution %4d: texel %.4f, worst edge offset %.4f (%.2f texels)\n", res, texel, worst,
                    worst / texel);
        // + the tessellated sphere's silhouette, up to r (1 - cos(pi / 64)) inside the exact one.
        EXPECT_LE(worst, texel + kRadius * (1 - std::cos(std::numbers::pi / 64)));
    }
}

TEST(ShadowEmulation, TwinShadowsPhongPerPixelAndGouraudOnlyAtVertices) {
    Scene s = sphere_over_floor(1.0, directional_down());
    s.render.shadows.filter = ShadowFilter::none;
    WorldMesh w = build_world(s);
    auto t0 = std::chrono::steady_clock::now();
    PipelineReference phong = render_pipeline_reference(s, w);
    std::printf("  twin with shadow maps: %.0f ms at %dx%d\n",
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(),
                s.render.width, s.render.height);
    const double dark = display_color(dvec3(kAmbientOnly), s.render).x;
    const double lit = display_color(dvec3(kFloorLit), s.render).x;
    const double texel = plan_frame_shadows(s, punctual_lights(s.lights), w.positions).layers.at(0).texel_scale;
    size_t inside = 0, outside = 0;
    for (int y = 0; y < s.render.height; ++y)
        for (int x = 0; x < s.render.width; ++x) {
            const uint32_t t = phong.triangle[size_t(y) * s.render.width + x];
            if (t == UINT32_MAX || w.face_objects[w.triangle_faces[t]] != 1u) continue;
            const double d = horizontal(floor_point(s, x, y)), c = phong.image.at(x, y)[0];
            if (d < kRadius - 3 * texel) {
                EXPECT_NEAR(c, dark, 1e-6);
                ++inside;
            } else if (d > kRadius + 3 * texel) {
                EXPECT_NEAR(c, lit, 1e-6);
                ++outside;
            }
        }
    EXPECT_GT(inside, 200u);
    EXPECT_GT(outside, 2000u);
    // Gouraud on the floor's one quad: its four corners are lit, so the shadow is gone (the
    // failure mode the 1990s pipeline shows).
    s.render.shading = Shading::gouraud;
    PipelineReference gouraud = render_pipeline_reference(s, w);
    for (int y = 0; y < s.render.height; ++y)
        for (int x = 0; x < s.render.width; ++x) {
            const uint32_t t = gouraud.triangle[size_t(y) * s.render.width + x];
            if (t == UINT32_MAX || w.face_objects[w.triangle_faces[t]] != 1u) continue;
            EXPECT_NEAR(gouraud.image.at(x, y)[0], lit, 1e-6);
        }
}

TEST(ShadowTwinGpu, EmulatedMapsMatchTheGpusAwayFromFaceEdges) {
    // The GPU's depth pass and the emulation's rays store the same depths (float against double),
    // so the shadowed images agree but at the few texels where a comparison is within rounding.
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    for (ShadowFilter filter : {ShadowFilter::none, ShadowFilter::pcf, ShadowFilter::smooth}) {
        Scene s = sphere_over_floor(1.0, point_at({0.8, 3.0, 0.5}));
        s.render.shadows.filter = filter;
        s.render.shadows.resolution = 256;
        auto gpu = r->render_float(s);
        ASSERT_TRUE(gpu.ok()) << gpu.error().message;
        WorldMesh w = build_world(s);
        PipelineReference twin = render_pipeline_reference(s, w);
        std::vector<uint8_t> edges = face_edge_mask(twin, w);
        size_t pixels = 0, off = 0, dark = 0;
        for (int y = 0; y < s.render.height; ++y)
            for (int x = 0; x < s.render.width; ++x) {
                if (edges[size_t(y) * s.render.width + x]) continue;
                ++pixels;
                const double d = std::abs(double(gpu->at(x, y)[0]) - double(twin.image.at(x, y)[0]));
                off += d > 1e-3;
                dark += twin.image.at(x, y)[0] < display_color(dvec3(kAmbientOnly + 1e-3), s.render).x;
            }
        std::printf("  filter %s: %zu of %zu pixels differ by more than 1e-3; %zu fully shadowed\n",
                    shadow_filter_name(filter), off, pixels, dark);
        EXPECT_GT(dark, 300u);
        EXPECT_LT(double(off), 0.005 * double(pixels));
    }
}

TEST(ShadowErrorModel, CoarseShadowMapsPredictMoreFloorError) {
    // The floor is planar, so its Phong twin is exact but for the shadow map: the predicted error
    // is the map's, and a 16^2 map's jagged edge costs more than a 2048^2 map's.
    auto floor_phong_error = [](int resolution) {
        Scene s = sphere_over_floor(1.0, directional_down());
        s.render.shadows.filter = ShadowFilter::none;
        s.render.shadows.resolution = resolution;
        ErrorModelOptions o;
        o.pixels = 2048;
        o.levels = {8};
        o.light_samples = {1};
        o.image_scope = false; // silhouettes would add their coverage error to both
        ErrorModel m = predict_errors(s, 1, o);
        for (const ObjectOption& c : m.objects.at(1).options)
            if (c.shading == Shading::phong) return c.error;
        ADD_FAILURE() << "no Phong option for the floor";
        return 0.0;
    };
    const double coarse = floor_phong_error(16), fine = floor_phong_error(2048);
    std::printf("  floor Phong error predicted: 16^2 map %.4f/255, 2048^2 map %.4f/255\n", coarse, fine);
    EXPECT_GT(coarse, 0.05);
    EXPECT_GT(coarse, 4 * fine);
}

} // namespace
} // namespace glint
