// Concave and non-planar polygons: triangulated so that the triangles cover the polygon exactly
// (scene/triangulate.h), drawn without filling their notches, and still one colour per polygon
// in flat shading.
#include "scene/normals.h"
#include "scene/triangulate.h"
#include "scene/world.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

namespace glint {
namespace {

// The shape: a 66-corner ring in XY (counter-clockwise seen from +Z) whose corners
// 50..65 are pulled in to radius 0.3, cutting a notch out of the fourth quadrant.
std::vector<dvec3> notched_ring(double z_wobble = 0.0) {
    std::vector<dvec3> p;
    for (int i = 0; i < 66; ++i) {
        const double a = 2 * M_PI * i / 66, r = i < 50 ? 1.0 : 0.3;
        p.push_back({r * std::cos(a), r * std::sin(a), z_wobble * std::sin(3 * a)});
    }
    return p;
}

double shoelace(const std::vector<dvec3>& p) {
    double a = 0;
    for (size_t i = 0; i < p.size(); ++i) a += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
    return a / 2;
}

bool inside_polygon(const std::vector<dvec3>& p, double x, double y) {
    bool in = false;
    for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
        if ((p[i].y > y) != (p[j].y > y) && x < (p[j].x - p[i].x) * (y - p[i].y) / (p[j].y - p[i].y) + p[i].x) in = !in;
    return in;
}

std::vector<uint32_t> corners(size_t n) {
    std::vector<uint32_t> c(n);
    for (size_t i = 0; i < n; ++i) c[i] = uint32_t(i);
    return c;
}

TEST(Triangulate, ConvexFaceIsTheFanAsBefore) {
    std::vector<dvec3> quad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.5, 1.2, 0}, {0, 1, 0}};
    auto c = corners(quad.size());
    std::vector<uint32_t> t;
    triangulate_face({&quad, c.data(), c.size()}, t);
    EXPECT_EQ(t, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
    EXPECT_TRUE(is_convex_face({&quad, c.data(), c.size()}));
}

TEST(Triangulate, CollinearCornersStayConvex) {
    std::vector<dvec3> square = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
    auto c = corners(square.size());
    EXPECT_TRUE(is_convex_face({&square, c.data(), c.size()}));
}

TEST(Triangulate, PentagramIsNotConvex) {
    std::vector<dvec3> star;
    for (int i = 0; i < 5; ++i) star.push_back({std::cos(4 * M_PI * i / 5), std::sin(4 * M_PI * i / 5), 0});
    auto c = corners(star.size());
    EXPECT_FALSE(is_convex_face({&star, c.data(), c.size()}));
}

// Ear clipping covers the ring exactly: n - 2 triangles, counter-clockwise, whose areas sum to
// the ring's and whose centroids all lie inside it (a fan puts triangles in the notch).
void expect_exact_cover(const std::vector<dvec3>& ring) {
    auto c = corners(ring.size());
    ASSERT_FALSE(is_convex_face({&ring, c.data(), c.size()}));
    std::vector<uint32_t> t;
    triangulate_face({&ring, c.data(), c.size()}, t);
    ASSERT_EQ(t.size(), 3 * (ring.size() - 2));
    double area = 0;
    for (size_t k = 0; k < t.size(); k += 3) {
        const dvec3 a = ring[t[k]], b = ring[t[k + 1]], d = ring[t[k + 2]];
        const double signed_area = ((b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x)) / 2;
        EXPECT_GT(signed_area, 0) << "triangle " << k / 3 << " is not counter-clockwise";
        area += signed_area;
        const dvec3 centre = (a + b + d) / 3.0;
        EXPECT_TRUE(inside_polygon(ring, centre.x, centre.y)) << "triangle " << k / 3 << " lies outside the ring";
    }
    EXPECT_NEAR(area, shoelace(ring), 1e-9);
}

TEST(Triangulate, ConcaveRingIsCoveredExactly) { expect_exact_cover(notched_ring()); }

TEST(Triangulate, NonPlanarConcaveRingIsCoveredExactlyInItsPlane) { expect_exact_cover(notched_ring(0.05)); }

TEST(Triangulate, DegenerateRingEndsWithNMinus2Triangles) {
    std::vector<dvec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 0, 0}, {3, 0, 0}};
    auto c = corners(line.size());
    std::vector<uint32_t> t;
    triangulate_face({&line, c.data(), c.size()}, t);
    EXPECT_EQ(t.size(), 3 * (line.size() - 2));
}

Scene ring_scene(Shading shading) {
    Scene s;
    s.camera.eye = {0, 0, 3};
    s.camera.target = {0, 0, 0};
    s.camera.fov_y_deg = 40;
    s.render.width = 160;
    s.render.height = 160;
    s.render.shading = shading;
    s.render.background = {0, 0, 0};
    Material m;
    m.ka = dvec3(0);
    m.kd = dvec3(0.8);
    s.materials.push_back(m);
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = notched_ring();
    std::vector<uint32_t> c = corners(mesh->positions.size());
    mesh->add_face(c.data(), c.size());
    Object o;
    o.shape = MeshShape{mesh, "ring"};
    o.normals = NormalMode::face;
    s.objects.push_back(o);
    Light l;
    l.type = LightType::directional;
    l.direction = {0.2, 0.3, -1};
    s.lights.push_back(l);
    return s;
}

// Pixel of the world point (x, y, 0) for ring_scene's camera.
std::pair<int, int> pixel_of(double x, double y) {
    const double half = 3 * std::tan(20 * M_PI / 180);
    return {int((x / half + 1) / 2 * 160), int((1 - y / half) / 2 * 160)};
}

TEST(ConcaveFace, NotchIsNotFilledAndFlatLightsThePolygonOnce) {
    auto r = test::make_renderer();
    ASSERT_TRUE(r);
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        auto image = r->render_float(ring_scene(shading));
        ASSERT_TRUE(image.ok()) << image.error().message;
        const auto [bx, by] = pixel_of(-0.5, 0.3);  // in the ring's body
        const auto [nx, ny] = pixel_of(0.5, -0.45); // in the notch: outside the polygon
        EXPECT_GT(image->at(bx, by)[0], 0.1f) << "the body is drawn";
        EXPECT_EQ(image->at(nx, ny)[0], 0.0f) << "the notch is background (a fan fills it)";
        // Every pixel whose centre is well inside the ring is drawn, every one well outside is not.
        const std::vector<dvec3> ring = notched_ring();
        const double half = 3 * std::tan(20 * M_PI / 180);
        size_t checked = 0;
        for (int y = 0; y < 160; ++y)
            for (int x = 0; x < 160; ++x) {
                const double wx = ((x + 0.5) / 160 * 2 - 1) * half, wy = (1 - (y + 0.5) / 160 * 2) * half;
                bool near_edge = false;
                for (double dx : {-0.03, 0.0, 0.03})
                    for (double dy : {-0.03, 0.0, 0.03})
                        near_edge |= inside_polygon(ring, wx + dx, wy + dy) != inside_polygon(ring, wx, wy);
                if (near_edge) continue;
                ++checked;
                ASSERT_EQ(image->at(x, y)[0] > 0.0f, inside_polygon(ring, wx, wy)) << "pixel " << x << "," << y;
            }
        EXPECT_GT(checked, 20000u);
        if (shading != Shading::flat) continue;
        // Flat: one colour for the whole polygon, bit for bit, though it is 64 triangles.
        const float* ref = image->at(bx, by);
        for (int y = 0; y < 160; ++y)
            for (int x = 0; x < 160; ++x) {
                const float* px = image->at(x, y);
                if (px[0] == 0.0f) continue;
                ASSERT_EQ(std::memcmp(px, ref, 3 * sizeof(float)), 0) << "pixel " << x << "," << y;
            }
    }
}

TEST(ConcaveFace, WorldMeshKeepsThePolygonAndItsCornerNumbers) {
    const Scene s = ring_scene(Shading::flat);
    const WorldMesh w = build_world(s);
    ASSERT_EQ(w.face_count(), 1u);
    ASSERT_EQ(w.triangle_count(), 64u);
    ASSERT_EQ(w.triangle_corners.size(), w.triangles.size());
    for (size_t i = 0; i < w.triangles.size(); ++i) EXPECT_EQ(w.triangles[i], w.face_indices[w.triangle_corners[i]]);
}

} // namespace
} // namespace glint
