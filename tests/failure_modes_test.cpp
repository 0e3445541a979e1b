// Stability where the methods fail: each known failure of flat, Gouraud and Phong shading and of
// distributed area lights, pinned down with numbers (printed) against the ground truth or the
// model itself. Scenes come from scenes/lecture/ where the lecture shows the effect.
#include "accuracy/configuration.h"
#include "accuracy/sweep.h"
#include "io/scene_json.h"
#include "model/lighting.h"
#include "scene/camera.h"
#include "scene/world.h"
#include "test_util.h"
#include "truth/ground_truth.h"
#include "truth/pipeline_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace glint {
namespace {

Scene lecture(const std::string& name, int size = 128) {
    auto s = load_scene(test::source_path("scenes/lecture/" + name));
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
    Scene scene = s.ok() ? s.value() : Scene{};
    double aspect = double(scene.render.width) / scene.render.height;
    scene.render.width = size;
    scene.render.height = std::max(1, int(std::lround(size / aspect)));
    scene.render.msaa = 1;
    return scene;
}

ImageF render(Renderer& r, const Scene& s) {
    auto img = r.render_float(s);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().message);
    return img.ok() ? img.value() : ImageF(s.render.width, s.render.height);
}

double luminance(const float* p) { return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; }

TEST(FailureModes, FlatErrorFallsLikeOneOverTessellation) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = lecture("sphere_shading.json", 160);
    s.materials[0].ks = dvec3(0); // diffuse only: the error is the facet's normal error, O(1/L)
    GroundTruth truth = render_ground_truth(s);
    std::vector<double> errors;
    for (int level : {8, 16, 32, 64}) {
        Scene c = apply_configuration(s, {Shading::flat, level, 0});
        errors.push_back(error_against_truth(render(*r, c), truth).mean);
        std::printf("  flat level %2d: mean error %.3f/255\n", level, errors.back());
    }
    for (size_t i = 1; i < errors.size(); ++i) {
        double order = std::log2(errors[i - 1] / errors[i]);
        std::printf("  observed order %zu: %.2f\n", i, order);
        EXPECT_GT(order, 0.75);
        EXPECT_LT(order, 1.25);
    }
}

// Along the middle row of the flat-shaded cylinder: the luminance steps where the facets meet.
struct Row {
    std::vector<double> lum;
    std::vector<uint32_t> face;
};
Row middle_row(const ImageF& img, const PipelineReference& ref, const WorldMesh& w) {
    Row row;
    int y = img.height / 2;
    for (int x = 0; x < img.width; ++x) {
        row.lum.push_back(luminance(img.at(x, y)));
        uint32_t t = ref.triangle[size_t(y) * img.width + x];
        row.face.push_back(t == UINT32_MAX ? UINT32_MAX : w.triangle_faces[t]);
    }
    return row;
}

TEST(FailureModes, MachBandJumpEqualsTheDifferenceOfCentroidEvaluations) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = lecture("mach_bands.json", 256);
    WorldMesh w = build_world(s);
    PipelineReference ref = render_pipeline_reference(s, w);
    ImageF flat = render(*r, s);
    Row row = middle_row(flat, ref, w);
    // The model at each face's centroid with its face normal, from the C++ reference.
    std::vector<PunctualLight> lights = punctual_lights(s.lights);
    ShadeContext ctx = shade_context(s, lights);
    auto centroid_lum = [&](uint32_t f) {
        dvec3 c = glm::clamp(shade(ctx, s.materials[w.face_materials[f]], w.face_centroids[f], w.face_normals[f]),
                             dvec3(0), dvec3(1));
        return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
    };
    int edges = 0;
    double biggest = 0;
    for (int x = 2; x + 3 < int(row.lum.size()); ++x) {
        uint32_t a = row.face[x], b = row.face[x + 1];
        if (a == b || a == UINT32_MAX || b == UINT32_MAX || row.face[x - 1] != a || row.face[x + 2] != b) continue;
        double jump = row.lum[x + 1] - row.lum[x];
        double expected = centroid_lum(b) - centroid_lum(a);
        EXPECT_NEAR(jump, expected, 1e-5) << "edge at x = " << x;
        biggest = std::max(biggest, std::abs(jump));
        ++edges;
    }
    std::printf("  %d facet edges on the row, largest jump %.1f/255\n", edges, biggest * 255);
    EXPECT_GE(edges, 4);
    EXPECT_GT(biggest * 255, 20.0); // the bands are plainly visible steps

    // Gouraud on the same cylinder: no jump, but a kink (slope change) at each vertex column,
    // which Phong does not have.
    auto kink_stats = [&](Shading shading, double* max_jump, double* max_kink) {
        Scene g = s;
        g.render.shading = shading;
        Row gr = middle_row(render(*r, g), ref, w);
        *max_jump = 0, *max_kink = 0;
        for (int x = 2; x + 3 < int(gr.lum.size()); ++x) {
            uint32_t a = gr.face[x], b = gr.face[x + 1];
            if (a == b || a == UINT32_MAX || b == UINT32_MAX || gr.face[x - 2] != a || gr.face[x + 3] != b) continue;
            double slope_left = gr.lum[x] - gr.lum[x - 1], slope_right = gr.lum[x + 2] - gr.lum[x + 1];
            double step = (gr.lum[x + 1] - gr.lum[x]) - 0.5 * (slope_left + slope_right);
            *max_jump = std::max(*max_jump, std::abs(step));
            *max_kink = std::max(*max_kink, std::abs(slope_right - slope_left));
        }
    };
    double gj, gk, pj, pk;
    kink_stats(Shading::gouraud, &gj, &gk);
    kink_stats(Shading::phong, &pj, &pk);
    std::printf("  gouraud: jump %.2f/255, kink %.3f/255 per pixel; phong: jump %.2f/255, kink %.3f/255\n", gj * 255,
                gk * 255, pj * 255, pk * 255);
    EXPECT_LT(gj * 255, 1.0); // continuous colour across the edge
    EXPECT_GT(gk, 2.0 * pk);  // the slope changes at Gouraud's edges (measured 2.7x Phong's curvature)
}

// Peak error of each mode against the truth on the lecture's failure scenes.
double peak_error(Renderer& r, Scene s, Shading shading, const GroundTruth& truth) {
    s.render.shading = shading;
    return error_against_truth(render(r, s), truth).max;
}

TEST(FailureModes, GouraudMissesAHighlightInsideOneLargeQuad) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = lecture("gouraud_missed_highlight.json");
    GroundTruth truth = render_ground_truth(s);
    double g = peak_error(*r, s, Shading::gouraud, truth), p = peak_error(*r, s, Shading::phong, truth);
    std::printf("  1-quad plane, close point light: peak error gouraud %.1f/255, phong %.2f/255\n", g, p);
    EXPECT_GT(g, 100.0);
    EXPECT_LT(p, 1.0);
}

TEST(FailureModes, GouraudMissesASpotBetweenVertices) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = lecture("gouraud_missed_spot.json");
    GroundTruth truth = render_ground_truth(s);
    double g = peak_error(*r, s, Shading::gouraud, truth), p = peak_error(*r, s, Shading::phong, truth);
    std::printf("  1-quad plane, narrow spot: peak error gouraud %.1f/255, phong %.2f/255\n", g, p);
    EXPECT_GT(g, 150.0);
    // Phong is exact but for pixels that straddle the hard cone edge in float.
    EXPECT_LT(error_against_truth(
                  [&] {
                      Scene q = s;
                      q.render.shading = Shading::phong;
                      return render(*r, q);
                  }(),
                  truth)
                  .mean,
              0.05);
}

TEST(FailureModes, AveragedNormalsRoundACubeWhileCreaseSplittingKeepsItExact) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = lecture("cube_averaged_normals.json", 192);
    // Object 0 has averaged normals, object 1 is split at 30 degrees. Measure each alone.
    auto alone = [&](size_t keep) {
        Scene one = s;
        one.objects = {s.objects[keep]};
        GroundTruth truth = render_ground_truth(one);
        ErrorSummary phong = [&] {
            Scene q = one;
            q.render.shading = Shading::phong;
            return error_against_truth(render(*r, q), truth);
        }();
        return phong;
    };
    ErrorSummary averaged = alone(0), split = alone(1);
    std::printf("  cube, phong: averaged normals mean %.2f/255 max %.1f/255; crease-split mean %.4f/255\n",
                averaged.mean, averaged.max, split.mean);
    EXPECT_GT(averaged.mean, 2.0);  // measured 5.0/255 mean
    EXPECT_GT(averaged.max, 100.0); // measured 173/255 at the rounded edges
    EXPECT_LT(split.mean, 0.05);
}

TEST(FailureModes, CorrugatedStripRendersFlatUnderGouraudWithAveragedNormals) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = lecture("corrugated_strip.json", 160);
    GroundTruth truth = render_ground_truth(s);
    ImageF gouraud = render(*r, s);
    // Spread of luminance over the strip's interior: the truth alternates bright/dark facets.
    std::vector<uint8_t> mask = silhouette_mask(truth.object, truth.image.width, truth.image.height);
    auto spread = [&](const ImageF& img) {
        double lo = 1e9, hi = -1e9;
        WorldMesh w = build_world(s);
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                size_t i = size_t(y) * img.width + x;
                if (mask[i] || truth.object[i] == UINT32_MAX) continue;
                // Away from the two end columns (which keep their tilted face normals).
                Ray ray = pixel_ray(s.camera, img.width, img.height, x + 0.5, y + 0.5);
                double t = -ray.origin.z / ray.direction.z;
                if (std::abs(ray.origin.x + t * ray.direction.x) > 1.3) continue;
                lo = std::min(lo, luminance(img.at(x, y)));
                hi = std::max(hi, luminance(img.at(x, y)));
            }
        return (hi - lo) * 255;
    };
    double g = spread(gouraud), t = spread(truth.image);
    std::printf("  corrugated strip: luminance spread gouraud %.2f/255, truth %.1f/255\n", g, t);
    EXPECT_LT(g, 1.0);
    EXPECT_GT(t, 50.0);
}

TEST(FailureModes, PhongConvergesOnTheSphereBelowHalfAnLsb) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = lecture("specular_highlight.json", 192);
    GroundTruth truth = render_ground_truth(s);
    double previous = 1e9;
    int reached = 0;
    for (int level : {4, 8, 16, 32, 64, 128}) {
        double e = error_against_truth(render(*r, apply_configuration(s, {Shading::phong, level, 0})), truth).mean;
        std::printf("  phong level %3d (%dx%d sphere): mean %.4f/255\n", level, 2 * level, level, e);
        EXPECT_LT(e, previous);
        previous = e;
        if (!reached && e < 0.5) reached = level;
    }
    std::printf("  phong reaches < 0.5/255 mean at level %d\n", reached);
    EXPECT_GT(reached, 0);
}

TEST(FailureModes, AreaLightErrorFallsWithSampleCountForEveryPattern) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    Scene s = lecture("tube_light.json", 128);
    GroundTruth truth = render_ground_truth(s);
    for (SamplePattern pattern : {SamplePattern::grid, SamplePattern::corners, SamplePattern::low_discrepancy}) {
        Scene p = s;
        for (Light& l : p.lights) l.pattern = pattern;
        std::string line;
        double first = 0, last = 0;
        for (int n : {1, 2, 4, 8, 16, 32, 64}) {
            Scene c = apply_configuration(p, {Shading::phong, 0, n});
            double e = error_against_truth(render(*r, c), truth).mean;
            line += " " + std::to_string(n) + ":" + std::to_string(e).substr(0, 6);
            if (n == 1) first = e;
            last = e;
        }
        const char* name = pattern == SamplePattern::grid      ? "grid"
                           : pattern == SamplePattern::corners ? "corners"
                                                               : "low-discrepancy";
        std::printf("  %-16s mean error by samples (1/255):%s\n", name, line.c_str());
        EXPECT_LT(last, first / 10) << name;
        if (pattern == SamplePattern::grid) {
            EXPECT_LT(last, 0.01) << "midpoint rule: O(1/N^2) on a smooth integrand";
        }
        if (pattern == SamplePattern::low_discrepancy) {
            EXPECT_GT(last, 0.1) << "Kronecker sequence in 1-D: O(1/N), slower than the grid";
        }
    }
}

TEST(FailureModes, NoNanOrInfForExtremeButLegalParameters) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    // A plane with a degenerate (zero-area) face and a zero-length input normal, under lights
    // at the extremes: on the surface with a = 0, grazing, shininess 0 and 1e4.
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}, {0, 0, 0}, {0, 0, 0}};
    mesh->normals = {{0, 1, 0}, {0, 0, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}};
    mesh->add_face({0, 3, 2, 1});
    mesh->add_face({4, 5, 4}); // zero area
    size_t checked = 0;
    for (double shininess : {0.0, 1.0, 1e4})
        for (int light_case = 0; light_case < 3; ++light_case)
            for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
                Scene s;
                s.camera.eye = {0, 2, 2};
                s.render.width = s.render.height = 48;
                s.render.shading = shading;
                Material m;
                m.ks = dvec3(1);
                m.shininess = shininess;
                s.materials.push_back(m);
                Object o;
                o.shape = MeshShape{mesh, "test"};
                s.objects.push_back(o);
                Light l;
                l.type = light_case == 2 ? LightType::directional : LightType::point;
                l.attenuation = {0, 0, 1};
                l.position = light_case == 0 ? dvec3(0, 0, 0) : dvec3(0.2, 1e-7, 0.1); // on / next to the surface
                l.direction = {1, -1e-9, 0};                                           // grazing
                s.lights.push_back(l);
                ImageF img = render(*r, s);
                for (float v : img.rgba)
                    ASSERT_TRUE(std::isfinite(v)) << "shininess " << shininess << " case " << light_case;
                ++checked;
            }
    EXPECT_EQ(checked, 27u);
}

} // namespace
} // namespace glint
