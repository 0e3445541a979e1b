// Shadow maps on the GPU, held against answers that need no renderer: a sphere over a floor,
// lit at 45 degrees, seen from straight above, casts an ellipse whose outline is known in closed
// form; a box resting on the floor detaches from its shadow by a gap that the bias sets. The
// failure modes of shadow maps (acne, peter-panning, jagged edges, Gouraud shadows) are measured
// here and their numbers printed (docs/shadows.md charts them).
#include "model/shadow_maps.h"
#include "render/frame_data.h"
#include "scene/camera.h"
#include "scene/world.h"
#include "shadow_charts.h"
#include "test_util.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

namespace glint {
namespace {
using test::make_renderer;

constexpr int kSize = 200; // pixels; the view is 4 x 4 world units: 50 pixels a unit
constexpr double kCos45 = 0.70710678118654752;

// Floor at y = 0 (8 x 8, `subdivisions` quads a side), a sphere of radius 0.5 at (0, 2, 0) and a
// directional light travelling along (1, -1, 0): the sphere's shadow is the ellipse centred at
// (2, 0, 0) with semi-axes 0.5 / cos 45 along x and 0.5 along z. The camera looks straight down
// (orthographic) at x in [-1, 3], z in [-2, 2].
Scene sphere_over_floor(int floor_subdivisions = 1) {
    Scene s;
    s.camera.projection = Projection::orthographic;
    s.camera.eye = {1, 10, 0};
    s.camera.target = {1, 0, 0};
    s.camera.up = {0, 0, -1};
    s.camera.ymag = 2;
    s.camera.near_plane = 0;
    s.camera.far_plane = 20;
    s.render.width = s.render.height = kSize;
    s.global_ambient = dvec3(0.1);
    Material floor_material;
    floor_material.ka = floor_material.kd = dvec3(0.8);
    floor_material.ks = dvec3(0.0);
    Material red;
    red.ka = red.kd = {0.8, 0.2, 0.2};
    red.ks = dvec3(0.0);
    s.materials = {floor_material, red};
    Object floor;
    floor.shape = PlaneShape{2, floor_subdivisions};
    floor.transform = glm::scale(glm::translate(dmat4(1.0), dvec3(1, 0, 0)), dvec3(4, 1, 4));
    floor.material = 0;
    Object sphere;
    sphere.shape = SphereShape{0.5, 64, 32};
    sphere.transform = glm::translate(dmat4(1.0), dvec3(0, 2, 0));
    sphere.material = 1;
    s.objects = {floor, sphere};
    Light sun;
    sun.type = LightType::directional;
    sun.direction = glm::normalize(dvec3(1, -1, 0));
    sun.ambient = dvec3(0.0);
    sun.shadows = true;
    s.lights = {sun};
    return s;
}

// Where pixel (x, y)'s ray meets the floor.
dvec3 floor_point(const Scene& s, int x, int y) {
    Ray ray = pixel_ray(s.camera, s.render.width, s.render.height, x + 0.5, y + 0.5);
    return ray.origin + ray.direction * (-ray.origin.y / ray.direction.y);
}

bool in_sphere_image(dvec3 p) { return p.x * p.x + p.z * p.z < 0.55 * 0.55; } // the sphere hides the floor

bool in_shadow_ellipse(dvec3 p) {
    const double a = 0.5 / kCos45, b = 0.5;
    return (p.x - 2) * (p.x - 2) / (a * a) + p.z * p.z / (b * b) < 1.0;
}

// Floor lit: 0.08 + 0.8 cos 45 = 0.646 (165/255); in shadow 0.08 (20/255).
bool dark(const Image8& img, int x, int y) { return img.at(x, y)[0] < 92; }

Image8 render(const Scene& s) {
    auto r = make_renderer();
    auto img = r->render(s);
    EXPECT_TRUE(img) << (img ? "" : img.error().message);
    EXPECT_EQ(r->validation_messages(), 0u);
    return img ? std::move(*img) : Image8{};
}

struct ShadowCount {
    size_t mismatched = 0; // floor pixels (outside the sphere's image) where dark != in the ellipse
    size_t shadowed = 0;   // floor pixels that are dark
    size_t acne = 0;       // dark floor pixels well outside the ellipse (2 pixels' margin)
    size_t lit = 0;        // floor pixels well outside the ellipse
};

// `margin`: how far outside the outline a dark pixel counts as acne (world units; a coarse map's
// staircase reaches a texel beyond it).
ShadowCount count(const Scene& s, const Image8& img, double margin = 2.0 / 50.0) {
    ShadowCount c;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            dvec3 p = floor_point(s, x, y);
            if (in_sphere_image(p)) continue;
            const bool d = dark(img, x, y), in = in_shadow_ellipse(p);
            c.mismatched += d != in;
            c.shadowed += d;
            // Well outside: the ellipse grown by the margin does not hold p.
            const double a = 0.5 / kCos45 + margin, b = 0.5 + margin;
            if ((p.x - 2) * (p.x - 2) / (a * a) + p.z * p.z / (b * b) >= 1.0) {
                ++c.lit;
                c.acne += d;
            }
        }
    return c;
}

TEST(ShadowRender, TheSpheresShadowIsTheEllipseTheGeometryGives) {
    Scene s = sphere_over_floor();
    Image8 img = render(s);
    ShadowCount c = count(s, img);
    const double expected = 3.14159265358979 * (0.5 / kCos45) * 0.5 * 50 * 50; // pixels
    std::printf("shadow: %zu dark floor pixels, the ellipse covers %.0f; %zu pixels disagree\n", c.shadowed, expected,
                c.mismatched);
    EXPECT_NEAR(double(c.shadowed), expected, 0.02 * expected);
    // Only along the outline: its length is about 2 pi sqrt((a^2+b^2)/2) x 50 = 191 pixels.
    EXPECT_LT(c.mismatched, 200u);
    EXPECT_EQ(c.acne, 0u);
    // The shadowed floor keeps its ambient light: global 0.1 x ka 0.8 = 20/255.
    int x = int(std::lround((2.0 - (-1.0)) / 4.0 * kSize - 0.5)), y = kSize / 2;
    EXPECT_NEAR(int(img.at(x, y)[0]), 20, 1);
}

TEST(ShadowRender, WithoutShadowsTheImageIsTheLocalModelsBytes) {
    Scene s = sphere_over_floor();
    Image8 shadowed = render(s);
    s.lights[0].shadows = false;
    Image8 plain = render(s);
    Scene untouched = sphere_over_floor();
    untouched.lights[0].shadows = false;
    untouched.render.shadows = ShadowSettings{};
    EXPECT_EQ(plain.rgba, render(untouched).rgba);
    EXPECT_EQ(count(s, plain).shadowed, 0u); // nothing casts
    EXPECT_NE(plain.rgba, shadowed.rgba);
    // On the floor, shadows change the ellipse and nothing else. On the sphere they may darken a
    // rim along the terminator, where N.L is near 0 and the light adds little (the shadow-map
    // terminator problem); its pixels are counted and printed.
    size_t floor_outside = 0, sphere_changed = 0, sphere_worst = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const int d = std::abs(int(plain.at(x, y)[0]) - int(shadowed.at(x, y)[0]));
            dvec3 p = floor_point(s, x, y);
            if (p.x * p.x + p.z * p.z < 0.5 * 0.5) {
                sphere_changed += d != 0;
                sphere_worst = std::max<size_t>(sphere_worst, d);
            } else if (!in_sphere_image(p)) {
                const double a = 0.5 / kCos45 + 0.04, b = 0.54;
                floor_outside += d != 0 && (p.x - 2) * (p.x - 2) / (a * a) + p.z * p.z / (b * b) >= 1.0;
            }
        }
    std::printf("terminator: %zu sphere pixels change, by at most %zu/255\n", sphere_changed, sphere_worst);
    EXPECT_EQ(floor_outside, 0u);
}

TEST(ShadowRender, SameBytesRunAfterRun) {
    Scene s = sphere_over_floor();
    s.render.shadows.filter = ShadowFilter::smooth;
    EXPECT_EQ(render(s).rgba, render(s).rgba);
}

// Every light type casts, in every shading mode, and each mode looks its own place up: Phong
// per pixel, Gouraud per vertex, flat at the polygon's lit point (the floor is finely divided, so
// each mode sees the shadow). The lights stand at (-2, 4, 0) or shine along (1, -1, 0): the
// sphere's shadow is centred at (2, 0, 0) for all of them.
struct LightCase {
    const char* name;
    std::function<Light()> make;
};

Light point_at_the_corner() {
    Light l;
    l.type = LightType::point;
    l.position = {-2, 4, 0};
    l.ambient = dvec3(0.0);
    l.diffuse = l.specular = dvec3(1.6);
    return l;
}

const LightCase kLightCases[] = {
    {"directional",
     [] {
         Light l;
         l.type = LightType::directional;
         l.direction = glm::normalize(dvec3(1, -1, 0));
         l.ambient = dvec3(0.0);
         return l;
     }},
    {"point", point_at_the_corner},
    {"spot",
     [] {
         Light l = point_at_the_corner();
         l.type = LightType::spot;
         l.direction = glm::normalize(dvec3(1, -1, 0));
         l.cutoff_deg = 30;
         return l;
     }},
    {"wide_spot",
     [] {
         Light l = point_at_the_corner();
         l.type = LightType::spot;
         l.direction = glm::normalize(dvec3(1, -1, 0));
         l.cutoff_deg = 85; // wider than one map: a cube
         return l;
     }},
    {"area",
     [] {
         Light l = point_at_the_corner();
         l.type = LightType::area;
         l.center = {-2, 4, 0};
         l.u = {0.2, 0, 0};
         l.v = {0, 0, 0.2};
         l.samples_u = l.samples_v = 2;
         return l;
     }},
};

TEST(ShadowRender, EveryLightTypeCastsInEveryShadingMode) {
    auto r = make_renderer();
    for (const LightCase& lc : kLightCases)
        for (Shading mode : {Shading::flat, Shading::gouraud, Shading::phong})
            for (AreaShadows area : {AreaShadows::per_sample, AreaShadows::shared}) {
                if (area == AreaShadows::shared && std::string(lc.name) != "area") continue;
                Scene s = sphere_over_floor(64);
                s.render.shading = mode;
                s.lights = {lc.make()};
                s.render.shadows.area = area;
                s.render.shadows.all = true;
                auto shadowed = r->render(s);
                s.render.shadows.all = false;
                auto plain = r->render(s);
                ASSERT_TRUE(shadowed && plain);
                SCOPED_TRACE(std::string(lc.name) + " " + std::to_string(int(mode)) + " area " +
                             std::to_string(int(area)));
                // (2, 0, 0): the shadow's centre; (2, 0, 1.5): lit floor beside it.
                const int cx = int((2.0 + 1.0) / 4.0 * kSize), cy = kSize / 2;
                const int side = cy + int(1.5 / 4.0 * kSize);
                EXPECT_GT(int(plain->at(cx, cy)[0]), 60);
                EXPECT_LE(int(shadowed->at(cx, cy)[0]), 22); // ambient only: 0.08
                EXPECT_NEAR(int(shadowed->at(cx, side)[0]), int(plain->at(cx, side)[0]), 1);
            }
    EXPECT_EQ(r->validation_messages(), 0u);
}

// ---- Failure modes ------------------------------------------------------------------------

// The world size of one texel of the scene's directional map.
double directional_texel(const Scene& s) {
    WorldMesh w = build_world(s);
    auto fd = build_frame_data(s, w);
    EXPECT_TRUE(fd);
    return fd->shadows.layers.at(0).texel_scale;
}

// Acne: with no bias, the floor shadows itself where its stored depth (at texel centres) lies
// in front of the depth looked up between them; the share of lit floor wrongly darkened falls to
// 0 as the bias grows. The floor is at 45 degrees to the light: the depth changes by one texel
// per texel, so a bias below half a texel leaves acne and one of a texel or more none.
TEST(ShadowFailureModes, AcneAgainstBias) {
    std::printf("acne: bias (texels, slope 0) -> share of lit floor wrongly shadowed\n");
    double share_at[6];
    const double biases[6] = {0.0, 0.1, 0.25, 0.5, 1.0, 2.0};
    auto r = make_renderer();
    for (int i = 0; i < 6; ++i) {
        Scene s = sphere_over_floor();
        s.render.shadows.filter = ShadowFilter::none;
        s.render.shadows.resolution = 256;
        s.render.shadows.bias = biases[i];
        s.render.shadows.slope_bias = 0;
        auto img = r->render(s);
        ASSERT_TRUE(img);
        ShadowCount c = count(s, *img);
        share_at[i] = double(c.acne) / double(c.lit);
        std::printf("  %.2f -> %.4f\n", biases[i], share_at[i]);
    }
    Chart chart{"Acne against bias (256 texels, filter none)", "constant bias (texels, slope bias 0)",
                "share of lit floor wrongly shadowed"};
    chart.log_x = chart.log_y = false;
    chart.series = {"measured"};
    chart.highlight_name = "";
    chart.join_series = true;
    for (int i = 0; i < 6; ++i) chart.points.push_back({biases[i], share_at[i], 0, "", false});
    test::write_chart_if_asked("acne_vs_bias", chart);
    EXPECT_GT(share_at[0], 0.2); // bias 0: acne over a good part of the floor
    EXPECT_EQ(share_at[4], 0.0); // one texel: none
    EXPECT_EQ(share_at[5], 0.0);
    for (int i = 1; i < 6; ++i) EXPECT_LE(share_at[i], share_at[i - 1] + 1e-9);
    // The defaults (1 texel + 1 x tan) leave none at any resolution.
    Scene s = sphere_over_floor();
    for (int res : {64, 1024}) {
        s.render.shadows.resolution = res;
        auto img = r->render(s);
        ASSERT_TRUE(img);
        // Acne is what lies beyond the outline's staircase (a texel plus two pixels).
        EXPECT_EQ(count(s, *img, 2.0 / 50.0 + 1.5 * directional_texel(s)).acne, 0u) << res;
    }
}

// Peter-panning: a thin wall standing on the floor (a card, 1 x 1, in the plane x = 0.5), lit at
// 45 degrees. A floor point at distance g behind its foot sees the wall at height g, sqrt(2) g
// nearer the light; the bias moves the comparison by `offset` = texel x (bias + slope x tan 45),
// so the shadow starts at g = offset / sqrt(2): a gap the bias sets, which the test measures in
// pixels. (A solid box hides this: the map holds its front faces, a box's depth away.)
TEST(ShadowFailureModes, PeterPanningGapGrowsWithTheBiasAsTheGeometrySays) {
    std::printf("peter-panning: bias (texels, slope 1) -> gap between the wall and its shadow (world units)\n");
    auto r = make_renderer();
    Chart chart{"Peter-panning gap against bias (512 texels)", "constant bias (texels)", "gap (scene units)"};
    chart.log_x = chart.log_y = false;
    chart.series = {"measured", "texel (bias + 1) / sqrt 2"};
    chart.highlight_name = "";
    chart.join_series = true;
    for (double bias : {1.0, 4.0, 8.0, 16.0, 24.0}) {
        Scene s = sphere_over_floor();
        Object wall;
        wall.shape = PlaneShape{1.0, 1};
        wall.transform =
            glm::rotate(glm::translate(dmat4(1.0), dvec3(0.5, 0.5, 0)), 1.5707963267948966, dvec3(0, 0, 1));
        wall.material = 1;
        s.objects[1] = wall;
        s.render.shadows.filter = ShadowFilter::none;
        s.render.shadows.resolution = 512;
        s.render.shadows.bias = bias;
        s.render.shadows.slope_bias = 1.0;
        auto img = r->render(s);
        ASSERT_TRUE(img);
        // Along the row z = 0 from the wall's foot (x = 0.5) toward +x: the first dark pixel.
        const int y = kSize / 2;
        double gap = -1;
        for (int x = 0; x < kSize; ++x) {
            dvec3 p = floor_point(s, x, y);
            if (p.x <= 0.5) continue;
            if (dark(*img, x, y)) {
                gap = p.x - 0.5;
                break;
            }
        }
        const double texel = directional_texel(s);
        const double expected = texel * (bias + 1.0) / std::sqrt(2.0);
        std::printf("  %5.1f -> %.4f (expected %.4f, texel %.4f)\n", bias, gap, expected, texel);
        chart.points.push_back({bias, gap, 0, "", false});
        chart.points.push_back({bias, expected, 1, "", false});
        // Within a pixel (0.02) and a texel's quantisation.
        EXPECT_NEAR(gap, expected, 0.02 + texel);
    }
    test::write_chart_if_asked("peter_panning_vs_bias", chart);
}

// Jagged edges: with one texel per lookup the outline is a staircase of map texels; the pixels
// that disagree with the exact ellipse fall about in half each time the resolution doubles
// (first order), down to what the image's own pixels resolve.
TEST(ShadowFailureModes, EdgeErrorFallsAtFirstOrderWithResolution) {
    std::printf("edges: resolution -> floor pixels disagreeing with the exact outline (none / pcf / smooth)\n");
    auto r = make_renderer();
    const int resolutions[5] = {32, 64, 128, 256, 512};
    size_t wrong[3][5];
    for (int f = 0; f < 3; ++f)
        for (int i = 0; i < 5; ++i) {
            Scene s = sphere_over_floor();
            s.render.shadows.filter = ShadowFilter(f);
            s.render.shadows.resolution = resolutions[i];
            auto img = r->render(s);
            ASSERT_TRUE(img);
            wrong[f][i] = count(s, *img).mismatched;
        }
    for (int i = 0; i < 5; ++i)
        std::printf("  %4d -> %5zu / %5zu / %5zu\n", resolutions[i], wrong[0][i], wrong[1][i], wrong[2][i]);
    Chart chart{"Shadow edge error against map resolution", "map resolution (texels per side)",
                "floor pixels off the exact outline"};
    chart.series = {"none", "pcf", "smooth"};
    chart.highlight_name = "";
    chart.join_series = true;
    for (int f = 0; f < 3; ++f)
        for (int i = 0; i < 5; ++i) chart.points.push_back({double(resolutions[i]), double(wrong[f][i]), f, "", false});
    test::write_chart_if_asked("edge_error_vs_resolution", chart);
    // Order between 32 and 128 (above that the image's 50 pixels a unit resolve no more).
    const double order = std::log2(double(wrong[0][0]) / double(wrong[0][2])) / 2.0;
    std::printf("  order (none, 32 -> 128): %.2f\n", order);
    EXPECT_GT(order, 0.6);
    EXPECT_LT(order, 1.6);
    for (int f = 0; f < 3; ++f) EXPECT_LT(wrong[f][4], wrong[f][0]);
}

// Gouraud lights the vertices and interpolates: a floor of one quad has its four corners in the
// light, so the shadow inside it vanishes; flat shading lights the quad once at its centroid,
// also in the light. Phong shows it. Finer floors bring Gouraud's shadow back, blurred across
// each polygon (the outline error stays larger than Phong's).
TEST(ShadowFailureModes, GouraudMissesAShadowInsideABigPolygon) {
    std::printf("gouraud: floor quads a side -> dark pixels (phong / gouraud / flat), mismatches\n");
    auto r = make_renderer();
    for (int subdivisions : {1, 8, 64}) {
        size_t dark_count[3], mismatch[3];
        for (Shading mode : {Shading::phong, Shading::gouraud, Shading::flat}) {
            Scene s = sphere_over_floor(subdivisions);
            s.objects[0].shading = mode;
            auto img = r->render(s);
            ASSERT_TRUE(img);
            ShadowCount c = count(s, *img);
            dark_count[int(mode)] = c.shadowed;
            mismatch[int(mode)] = c.mismatched;
        }
        std::printf("  %2d -> %zu / %zu / %zu; mismatched %zu / %zu / %zu\n", subdivisions,
                    dark_count[int(Shading::phong)], dark_count[int(Shading::gouraud)], dark_count[int(Shading::flat)],
                    mismatch[int(Shading::phong)], mismatch[int(Shading::gouraud)], mismatch[int(Shading::flat)]);
        EXPECT_GT(dark_count[int(Shading::phong)], 2500u);
        if (subdivisions == 1) {
            EXPECT_EQ(dark_count[int(Shading::gouraud)], 0u);
            EXPECT_EQ(dark_count[int(Shading::flat)], 0u);
        }
        if (subdivisions == 64) {
            EXPECT_GT(dark_count[int(Shading::gouraud)], 1500u);
            EXPECT_GT(mismatch[int(Shading::gouraud)], mismatch[int(Shading::phong)]);
        }
    }
}

} // namespace
} // namespace glint
