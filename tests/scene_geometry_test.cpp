// Scene geometry: primitives, normals, area-light samples and the world mesh. Expected values are
// worked out by hand from the documented parametrisations (see each test's comment).
#include "scene/area_light.h"
#include "scene/normals.h"
#include "scene/primitives.h"
#include "scene/world.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace glint {
namespace {

constexpr double eps = 1e-12;
const double pi = glm::pi<double>();

::testing::AssertionResult vec_near(const dvec3& actual, const dvec3& expected, double tol) {
    if (glm::all(glm::lessThanEqual(glm::abs(actual - expected), dvec3(tol)))) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "(" << actual.x << ", " << actual.y << ", " << actual.z
                                         << ") is not within " << tol << " of (" << expected.x << ", " << expected.y
                                         << ", " << expected.z << ")";
}
#define EXPECT_VEC_NEAR(actual, expected, tol) EXPECT_TRUE(vec_near((actual), (expected), (tol)))

bool is_unit(const dvec3& n) { return std::isfinite(n.x + n.y + n.z) && std::abs(glm::length(n) - 1) < 1e-12; }

void expect_unit_normals(const Mesh& mesh) {
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    for (size_t v = 0; v < mesh.normals.size(); ++v) EXPECT_TRUE(is_unit(mesh.normals[v])) << "vertex " << v;
}

std::vector<uint32_t> face(const Mesh& mesh, size_t f) {
    return {mesh.face_indices.begin() + mesh.face_offsets[f], mesh.face_indices.begin() + mesh.face_offsets[f + 1]};
}

// Every face's Newell normal points away from `centre` (convex shapes around it), and every
// vertex normal of the face lies on the same side as the face.
void expect_outward(const Mesh& mesh, dvec3 centre) {
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        const dvec3 n = face_normal(mesh, f);
        ASSERT_TRUE(is_unit(n)) << "face " << f;
        EXPECT_GT(glm::dot(n, face_centroid(mesh, f) - centre), 0) << "face " << f;
        if (!mesh.normals.empty()) {
            for (uint32_t v : face(mesh, f)) EXPECT_GT(glm::dot(n, mesh.normals[v]), 0) << "face " << f;
        }
    }
}

// Position identity for welding in the tests: exact bits, -0 folded onto +0.
using Key = std::tuple<uint64_t, uint64_t, uint64_t>;
Key key(dvec3 p) {
    const auto b = [](double d) { return std::bit_cast<uint64_t>(d == 0 ? 0.0 : d); };
    return {b(p.x), b(p.y), b(p.z)};
}

// ---------------------------------------------------------------------------------------------
// Sphere

// Vertex (i, j) sits at theta = pi i/rings, phi = 2 pi j/segments with normal
// (sin t cos p, cos t, sin t sin p); radius 2, 4 rings, 8 segments.
TEST(Sphere, SphereVertexFollowsDocumentedParametrisation) {
    const Mesh m = make_sphere({2, 8, 4});
    ASSERT_EQ(m.positions.size(), size_t(5 * 9));
    const auto at = [](int i, int j) { return size_t(i * 9 + j); };
    for (int i = 0; i <= 4; ++i)
        for (int j = 0; j <= 8; ++j) {
            const double t = pi * i / 4, p = 2 * pi * j / 8;
            const dvec3 n{std::sin(t) * std::cos(p), std::cos(t), std::sin(t) * std::sin(p)};
            EXPECT_VEC_NEAR(m.normals[at(i, j)], n, eps);
            EXPECT_VEC_NEAR(m.positions[at(i, j)], 2.0 * n, eps);
        }
    // theta = phi = pi/4: sin t cos p = 1/2, cos t = sqrt(2)/2.
    EXPECT_VEC_NEAR(m.positions[at(1, 1)], dvec3(1, std::sqrt(2.0), 1), eps);
    EXPECT_VEC_NEAR(m.positions[at(2, 2)], dvec3(0, 0, 2), eps);  // equator, phi = pi/2: +Z
    EXPECT_VEC_NEAR(m.positions[at(2, 4)], dvec3(-2, 0, 0), eps); // equator, phi = pi: -X
    EXPECT_VEC_NEAR(m.positions[at(4, 3)], dvec3(0, -2, 0), eps); // south pole
}

TEST(Sphere, PoleRowsAreTrianglesOtherRowsQuads) {
    const Mesh m = make_sphere({1, 8, 4});
    ASSERT_EQ(m.face_count(), size_t(4 * 8));
    for (size_t f = 0; f < m.face_count(); ++f) {
        const size_t row = f / 8;
        EXPECT_EQ(m.face_size(f), row == 0 || row == 3 ? 3u : 4u) << "face " << f;
    }
}

TEST(Sphere, SeamAndPoleVerticesCoincideExactly) {
    const Mesh m = make_sphere({1.5, 7, 5});
    for (int i = 0; i <= 5; ++i) EXPECT_EQ(key(m.positions[i * 8]), key(m.positions[i * 8 + 7])) << "row " << i;
    for (int j = 0; j <= 7; ++j) {
        EXPECT_EQ(key(m.positions[j]), key(dvec3(0, 1.5, 0)));
        EXPECT_EQ(key(m.positions[5 * 8 + j]), key(dvec3(0, -1.5, 0)));
    }
}

TEST(Sphere, WindsCounterClockwiseFromOutside) { expect_outward(make_sphere({1, 12, 6}), dvec3(0)); }

// The mesh is symmetric under reflection in the meridian plane of every vertex, so its averaged
// normal has no component along the phi tangent (-sin p, 0, cos p); at the poles it is the axis.
// The seam copies are welded and so get the same normal.
TEST(Sphere, AveragedNormalsWeldTheSeamAndStayInTheMeridianPlane) {
    const SphereShape s{1, 10, 6};
    const Mesh m = with_normals(make_sphere(s), NormalMode::average, 0);
    expect_unit_normals(m);
    for (int i = 0; i <= 6; ++i) {
        EXPECT_EQ(m.normals[i * 11], m.normals[i * 11 + 10]) << "row " << i;
        for (int j = 0; j <= 10; ++j) {
            const double p = 2 * pi * j / 10;
            EXPECT_NEAR(glm::dot(m.normals[i * 11 + j], dvec3(-std::sin(p), 0, std::cos(p))), 0, eps);
        }
    }
    EXPECT_VEC_NEAR(m.normals[0], dvec3(0, 1, 0), eps);
    EXPECT_VEC_NEAR(m.normals[6 * 11], dvec3(0, -1, 0), eps);
}

// ---------------------------------------------------------------------------------------------
// Icosphere, plane, cube

// Each subdivision splits every triangle in four: F = 20 * 4^s, E = 30 * 4^s, and Euler's
// V - E + F = 2 gives V = 10 * 4^s + 2.
TEST(Icosphere, CountsFollowSubdivisionAndVerticesLieOnTheSphere) {
    for (int s = 0; s <= 3; ++s) {
        const Mesh m = make_icosphere({0.75, s});
        const size_t p = size_t(1) << (2 * s);
        EXPECT_EQ(m.face_count(), 20 * p);
        EXPECT_EQ(m.positions.size(), 10 * p + 2);
        for (size_t v = 0; v < m.positions.size(); ++v) {
            EXPECT_NEAR(glm::length(m.positions[v]), 0.75, eps);
            EXPECT_VEC_NEAR(m.normals[v], m.positions[v] / 0.75, eps);
        }
        expect_outward(m, dvec3(0));
    }
}

TEST(Plane, IsASubdividedGridInXZFacingUp) {
    const Mesh m = make_plane({2, 3});
    ASSERT_EQ(m.positions.size(), 16u);
    ASSERT_EQ(m.face_count(), 9u);
    for (int k = 0; k <= 3; ++k)
        for (int i = 0; i <= 3; ++i)
            EXPECT_VEC_NEAR(m.positions[k * 4 + i], dvec3(-1 + 2.0 * i / 3, 0, -1 + 2.0 * k / 3), eps);
    for (const dvec3& n : m.normals) EXPECT_EQ(n, dvec3(0, 1, 0));
    for (size_t f = 0; f < m.face_count(); ++f) {
        EXPECT_EQ(m.face_size(f), 4u);
        EXPECT_VEC_NEAR(face_normal(m, f), dvec3(0, 1, 0), eps);
    }
}

// The surface of an (n+1)^3 lattice has (n+1)^3 - (n-1)^3 points and 6 n^2 quads.
TEST(Cube, SharesCornerPositionsAndHasNoNormals) {
    for (int n : {1, 2, 3}) {
        const Mesh m = make_cube({2, n});
        EXPECT_EQ(m.positions.size(), size_t((n + 1) * (n + 1) * (n + 1) - (n - 1) * (n - 1) * (n - 1)));
        EXPECT_EQ(m.face_count(), size_t(6 * n * n));
        EXPECT_TRUE(m.normals.empty());
        std::set<Key> unique;
        for (const dvec3& p : m.positions) {
            unique.insert(key(p));
            EXPECT_NEAR(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 1, eps);
        }
        EXPECT_EQ(unique.size(), m.positions.size());
        expect_outward(m, dvec3(0));
    }
}

// A vertex on side +-a takes the normals of the quads around it: a corner one quad of each of 3
// sides, an edge vertex two of each of 2 sides, an inner vertex four of one side. So its normal
// is normalize(sum of sign(p_a) e_a over the sides it lies on): the diagonal at corners.
TEST(Cube, CubeAveragedNormalsPointAlongDiagonals) {
    for (int n : {1, 2}) {
        const Mesh m = with_normals(make_cube({1, n}), NormalMode::average, 0);
        ASSERT_EQ(m.positions.size(), size_t((n + 1) * (n + 1) * (n + 1) - (n - 1) * (n - 1) * (n - 1)));
        for (size_t v = 0; v < m.positions.size(); ++v) {
            const dvec3 p = m.positions[v];
            dvec3 expected(0);
            for (int a = 0; a < 3; ++a)
                if (std::abs(std::abs(p[a]) - 0.5) < eps) expected[a] = p[a] > 0 ? 1 : -1;
            EXPECT_VEC_NEAR(m.normals[v], glm::normalize(expected), eps);
        }
    }
    const Mesh m = with_normals(make_cube({1, 1}), NormalMode::average, 0);
    for (size_t v = 0; v < 8; ++v) EXPECT_NEAR(std::abs(m.normals[v].x), 1 / std::sqrt(3.0), eps);
}

TEST(Cube, FaceNormalsSplitEveryCornerThreeWays) {
    const Mesh m = with_normals(make_cube({1, 1}), NormalMode::face, 0);
    EXPECT_EQ(m.positions.size(), 24u);
    for (size_t f = 0; f < m.face_count(); ++f)
        for (uint32_t v : face(m, f)) EXPECT_EQ(m.normals[v], face_normal(m, f));
}

// Cube sides meet at 90 degrees: a 30-degree crease keeps every side apart (24 vertices, face
// normals); a 100-degree crease joins all three sides at a corner (8 vertices, diagonals).
TEST(Normals, CreaseAngleSplitsCubeCorners) {
    const Mesh sharp = with_normals(make_cube({1, 1}), NormalMode::average, 30);
    EXPECT_EQ(sharp.positions.size(), 24u);
    for (size_t f = 0; f < sharp.face_count(); ++f)
        for (uint32_t v : face(sharp, f)) EXPECT_VEC_NEAR(sharp.normals[v], face_normal(sharp, f), eps);

    const Mesh soft = with_normals(make_cube({1, 1}), NormalMode::average, 100);
    EXPECT_EQ(soft.positions.size(), 8u);
    for (size_t v = 0; v < soft.positions.size(); ++v)
        EXPECT_VEC_NEAR(soft.normals[v], glm::normalize(glm::sign(soft.positions[v])), eps);

    // Exactly 90 degrees counts as "within": the sides join.
    EXPECT_EQ(with_normals(make_cube({1, 1}), NormalMode::average, 90).positions.size(), 8u);
}

// With a crease, faces of a smooth region still share: on a flat subdivided plane every corner
// has the same normal, so no vertex splits.
TEST(Normals, CreaseKeepsSmoothRegionsShared) {
    const Mesh m = with_normals(make_plane({2, 4}), NormalMode::average, 20);
    EXPECT_EQ(m.positions.size(), 25u);
    for (const dvec3& n : m.normals) EXPECT_EQ(n, dvec3(0, 1, 0));
}

// ---------------------------------------------------------------------------------------------
// Cylinder, torus, disk

TEST(Cylinder, SideNormalsAreRadialAndCapsAreSinglePolygons) {
    const Mesh m = make_cylinder({0.5, 1, 8, true});
    ASSERT_EQ(m.face_count(), 8u + 2u);
    ASSERT_EQ(m.positions.size(), 2u * 9u + 2u * 8u);
    for (int j = 0; j <= 8; ++j) {
        const double p = 2 * pi * j / 8;
        const dvec3 n{std::cos(p), 0, std::sin(p)};
        EXPECT_VEC_NEAR(m.normals[2 * j], n, eps);
        EXPECT_VEC_NEAR(m.positions[2 * j], dvec3(0.5 * n.x, -0.5, 0.5 * n.z), eps);
        EXPECT_VEC_NEAR(m.positions[2 * j + 1], dvec3(0.5 * n.x, 0.5, 0.5 * n.z), eps);
    }
    EXPECT_VEC_NEAR(m.positions[4], dvec3(0, -0.5, 0.5), eps); // phi = pi/2: +Z
    for (size_t f = 8; f < 10; ++f) {
        EXPECT_EQ(m.face_size(f), 8u);
        const dvec3 n = face_normal(m, f);
        EXPECT_VEC_NEAR(n, dvec3(0, face_centroid(m, f).y > 0 ? 1 : -1, 0), eps);
        for (uint32_t v : face(m, f)) EXPECT_EQ(m.normals[v], n);
    }
    expect_outward(m, dvec3(0));
    EXPECT_EQ(make_cylinder({0.5, 1, 8, false}).face_count(), 8u);
}

// Vertex (i, j) = ((R + r cos t) cos p, r sin t, (R + r cos t) sin p), p = 2 pi i/segments,
// t = 2 pi j/rings, normal (cos t cos p, sin t, cos t sin p).
TEST(Torus, VertexFollowsParametrisationAndFacesPointOutOfTheTube) {
    const Mesh m = make_torus({1, 0.25, 8, 4});
    ASSERT_EQ(m.positions.size(), 9u * 5u);
    const auto at = [](int i, int j) { return size_t(i * 5 + j); };
    EXPECT_VEC_NEAR(m.positions[at(0, 0)], dvec3(1.25, 0, 0), eps);
    EXPECT_VEC_NEAR(m.normals[at(0, 0)], dvec3(1, 0, 0), eps);
    EXPECT_VEC_NEAR(m.positions[at(0, 1)], dvec3(1, 0.25, 0), eps);
    EXPECT_VEC_NEAR(m.normals[at(0, 1)], dvec3(0, 1, 0), eps);
    EXPECT_VEC_NEAR(m.positions[at(2, 2)], dvec3(0, 0, 0.75), eps); // inner equator at +Z
    EXPECT_VEC_NEAR(m.normals[at(2, 2)], dvec3(0, 0, -1), eps);     // points at the axis
    for (size_t f = 0; f < m.face_count(); ++f) {
        const dvec3 c = face_centroid(m, f);
        const dvec3 ring = glm::normalize(dvec3(c.x, 0, c.z)); // nearest point of the core circle
        EXPECT_GT(glm::dot(face_normal(m, f), c - ring), 0) << "face " << f;
    }
}

TEST(Disk, IsATriangleFanFromACentreVertexFacingUp) {
    const Mesh m = make_disk({2, 4});
    ASSERT_EQ(m.positions.size(), 5u);
    EXPECT_EQ(m.positions[0], dvec3(0));
    EXPECT_VEC_NEAR(m.positions[2], dvec3(0, 0, 2), eps); // ring vertex 1: phi = pi/2
    ASSERT_EQ(m.face_count(), 4u);
    for (size_t f = 0; f < m.face_count(); ++f) {
        EXPECT_EQ(m.face_size(f), 3u);
        EXPECT_EQ(face(m, f)[0], 0u);
        EXPECT_VEC_NEAR(face_normal(m, f), dvec3(0, 1, 0), eps);
    }
    for (const dvec3& n : m.normals) EXPECT_EQ(n, dvec3(0, 1, 0));
}

// ---------------------------------------------------------------------------------------------
// Zig-zag

// width 4, amplitude 0.5, 8 folds: fold lines 4/8 apart rise or fall 2 * 0.5, end half segments
// rise 0.5 over 0.25, so every face has slope s = 2 and normal (-+2, 0, 1)/sqrt(5).
TEST(Zigzag, FacesAlternateMirrorImageSlopes) {
    const Mesh m = make_zigzag({4, 1, 0.5, 8});
    ASSERT_EQ(m.face_count(), 9u);
    ASSERT_EQ(m.positions.size(), 20u);
    for (size_t f = 0; f < m.face_count(); ++f)
        EXPECT_VEC_NEAR(face_normal(m, f), dvec3(f % 2 == 0 ? -2 : 2, 0, 1) / std::sqrt(5.0), eps) << f;
    for (const dvec3& p : m.positions) {
        EXPECT_LE(std::abs(p.x), 2 + eps);
        EXPECT_NEAR(std::abs(p.y), 0.5, eps);
        EXPECT_LE(std::abs(p.z), 0.5 + eps);
    }
    EXPECT_VEC_NEAR(m.positions[0], dvec3(-2, -0.5, 0), eps);
    EXPECT_VEC_NEAR(m.positions[2], dvec3(-1.75, -0.5, 0.5), eps); // first fold: a ridge
    EXPECT_VEC_NEAR(m.positions[4], dvec3(-1.25, -0.5, -0.5), eps);
    EXPECT_VEC_NEAR(m.positions[19], dvec3(2, 0.5, 0), eps);
}

// At every fold the two faces are mirror images, so the lecture's n = sum/|sum| is exactly +Z
// there, although no face is horizontal.
TEST(Zigzag, ZigzagAveragedNormalsAllPointPlusZAtTheFolds) {
    for (int folds : {1, 2, 3, 8}) {
        const Mesh m = with_normals(make_zigzag({4, 1, 0.5, folds}), NormalMode::average, 0);
        ASSERT_EQ(m.positions.size(), size_t(2 * (folds + 2)));
        for (size_t v = 2; v < m.positions.size() - 2; ++v) EXPECT_VEC_NEAR(m.normals[v], dvec3(0, 0, 1), eps) << v;
    }
}

// The end lines lie on one face only (documented): with 3 folds, s = 2 * 0.5 * 3/4 = 3/4, so
// the first face (rising) has normal (-0.6, 0, 0.8) and the last (falling from the ridge)
// (0.6, 0, 0.8).
TEST(Zigzag, EndVerticesCarryTheirOnlyFaceNormal) {
    const Mesh m = with_normals(make_zigzag({4, 1, 0.5, 3}), NormalMode::average, 0);
    EXPECT_VEC_NEAR(m.normals[0], dvec3(-0.6, 0, 0.8), eps);
    EXPECT_VEC_NEAR(m.normals[1], dvec3(-0.6, 0, 0.8), eps);
    EXPECT_VEC_NEAR(m.normals[8], dvec3(0.6, 0, 0.8), eps);
    EXPECT_VEC_NEAR(m.normals[9], dvec3(0.6, 0, 0.8), eps);
}

// ---------------------------------------------------------------------------------------------
// Normals

// Skew quad (0,0,0) (1,0,0) (1,1,1) (0,1,0): sum of p_i x p_{i+1} = (0,-1,1) + (-1,0,1) =
// (-1,-1,2), which is Newell's normal (its projected areas are -1/2, -1/2 and 1).
TEST(Normals, FaceNormalFollowsNewellForANonPlanarQuad) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0}};
    m.add_face({0, 1, 2, 3});
    EXPECT_VEC_NEAR(face_normal(m, 0), dvec3(-1, -1, 2) / std::sqrt(6.0), eps);
    EXPECT_VEC_NEAR(face_centroid(m, 0), dvec3(0.5, 0.5, 0.25), eps);
    // Far from the origin the answer is the same (translation invariance).
    for (dvec3& p : m.positions) p += dvec3(1e6, -2e6, 3e6);
    EXPECT_VEC_NEAR(face_normal(m, 0), dvec3(-1, -1, 2) / std::sqrt(6.0), 1e-9);
}

TEST(Normals, DegenerateFacesHaveZeroFaceNormal) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    m.add_face({0, 1, 2}); // collinear
    m.add_face({0, 0, 1}); // repeated vertex
    m.add_face({0, 1});    // not a polygon
    m.add_face({1, 1, 1, 1});
    for (size_t f = 0; f < m.face_count(); ++f) EXPECT_EQ(face_normal(m, f), dvec3(0)) << f;
}

// Face A (0,1,2) has normal +Z; the collinear face B and the repeated-vertex face C contribute
// nothing; vertex 6 is unused. A's vertices get +Z, the rest +Y, in every mode.
TEST(Normals, NoNaNNormalsForDegenerateFaces) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {7, 0, 0}, {9, 9, 9}};
    m.add_face({0, 1, 2});
    m.add_face({3, 4, 5});
    m.add_face({0, 0, 1});
    for (NormalMode mode : {NormalMode::automatic, NormalMode::average, NormalMode::face})
        for (double crease : {0.0, 45.0}) {
            const Mesh out = with_normals(m, mode, crease);
            expect_unit_normals(out);
            for (size_t f = 0; f < out.face_count(); ++f)
                for (uint32_t v : face(out, f)) {
                    const bool on_a = out.positions[v].x < 2 && out.positions[v].z == 0;
                    const bool face_mode_degenerate = mode == NormalMode::face && f != 0;
                    EXPECT_EQ(out.normals[v], on_a && !face_mode_degenerate ? dvec3(0, 0, 1) : dvec3(0, 1, 0))
                        << "mode " << int(mode) << " crease " << crease << " face " << f;
                }
        }
    EXPECT_EQ(with_normals(m, NormalMode::average, 0).normals[6], dvec3(0, 1, 0));
}

// Two faces on the same triangle, wound opposite ways: their normals cancel, and the vertices
// fall back to a face normal rather than to zero.
TEST(Normals, CancellingFacesFallBackToAFaceNormal) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.add_face({0, 1, 2});
    m.add_face({0, 2, 1});
    const Mesh out = with_normals(m, NormalMode::average, 0);
    expect_unit_normals(out);
    for (const dvec3& n : out.normals) EXPECT_EQ(std::abs(n.z), 1.0);
}

// T1 = (0,0,0) (1,0,0) (0,1,0): normal +Z. T2 = (-0,0,0) (0,0,1) (1,0,0): cross((0,0,1),(1,0,-1))
// = (0,1,0). They share the positions (0,0,0) (spelled -0 in T2) and (1,0,0) but no vertex; the
// shared positions average to (0,1,1)/sqrt(2).
TEST(Normals, AverageWeldsExactlyEqualPositionsIncludingSignedZero) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-0.0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {1, 0, 1e-300}};
    m.add_face({0, 1, 2});
    m.add_face({3, 4, 5});
    const Mesh out = with_normals(m, NormalMode::average, 0);
    ASSERT_EQ(out.positions.size(), m.positions.size()); // no splitting without creases
    const dvec3 shared = dvec3(0, 1, 1) / std::sqrt(2.0);
    for (size_t v : {0u, 1u, 3u, 5u}) EXPECT_VEC_NEAR(out.normals[v], shared, eps) << v;
    EXPECT_VEC_NEAR(out.normals[2], dvec3(0, 0, 1), eps);
    EXPECT_VEC_NEAR(out.normals[4], dvec3(0, 1, 0), eps);
    EXPECT_EQ(out.normals[6], dvec3(0, 1, 0)); // nearly but not exactly (1,0,0): unused, +Y
}

TEST(Normals, AutomaticKeepsGivenNormalsAndRepairsUnusableOnes) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.normals = {{0, 0, 2}, {0, 0, 0}, {1, std::nan(""), 0}};
    m.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.add_face({0, 1, 2});
    const Mesh out = with_normals(m, NormalMode::automatic, 0);
    EXPECT_EQ(out.normals[0], dvec3(0, 0, 1));
    EXPECT_VEC_NEAR(out.normals[1], dvec3(0, 0, 1), eps);
    EXPECT_VEC_NEAR(out.normals[2], dvec3(0, 0, 1), eps);
    EXPECT_EQ(out.colors, m.colors);

    m.normals = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; // kept even where they disagree with the face
    EXPECT_EQ(with_normals(m, NormalMode::automatic, 0).normals, m.normals);
    EXPECT_EQ(with_normals(m, NormalMode::average, 0).normals[0], dvec3(0, 0, 1));
}

TEST(Normals, FaceModeCopiesColoursToSplitVertices) {
    Mesh m = make_cube({1, 1});
    for (const dvec3& p : m.positions) m.colors.push_back(p + 0.5);
    const Mesh out = with_normals(m, NormalMode::face, 0);
    ASSERT_EQ(out.colors.size(), out.positions.size());
    for (size_t v = 0; v < out.positions.size(); ++v) EXPECT_EQ(out.colors[v], out.positions[v] + 0.5);
}

// ---------------------------------------------------------------------------------------------
// Teapot

// Boundary edges of a mesh after welding exactly equal positions; edges used more than twice
// are counted separately.
struct EdgeCounts {
    size_t boundary = 0, nonmanifold = 0;
};
EdgeCounts count_edges(const Mesh& m) {
    std::map<Key, uint32_t> ids;
    std::vector<uint32_t> id(m.positions.size());
    for (size_t v = 0; v < m.positions.size(); ++v)
        id[v] = ids.try_emplace(key(m.positions[v]), uint32_t(ids.size())).first->second;
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    for (size_t f = 0; f < m.face_count(); ++f) {
        const std::vector<uint32_t> fv = face(m, f);
        for (size_t k = 0; k < fv.size(); ++k) {
            const uint32_t a = id[fv[k]], b = id[fv[(k + 1) % fv.size()]];
            if (a != b) ++uses[std::minmax(a, b)];
        }
    }
    EdgeCounts c;
    for (const auto& [edge, n] : uses) c.boundary += n == 1, c.nonmanifold += n > 2;
    return c;
}

// Facts from the data (teapot_data.cpp): 32 patches; the knob's top and the bottom's centre are
// collapsed patch edges (8 patches, one collapsed edge each, so n triangles each); the open patch
// edges are the rim's inner edge (4 patches, r = 1.4) and the lid's outer edge (4, r = 1.3),
// which leave the classic gap, and both ends of the handle (2 + 2) and of the spout (2 + 2),
// which stop at the body: 16 open edges of n segments. Every other patch edge is shared.
TEST(Teapot, TeapotHasNoNaNAndIsClosedEnough) {
    const int n = 6;
    const Mesh m = make_teapot({2, n});
    ASSERT_EQ(m.positions.size(), size_t(32 * (n + 1) * (n + 1)));
    ASSERT_EQ(m.face_count(), size_t(32 * n * n));
    expect_unit_normals(m);
    size_t triangles = 0;
    for (size_t f = 0; f < m.face_count(); ++f) triangles += m.face_size(f) == 3;
    EXPECT_EQ(triangles, size_t(8 * n));

    const EdgeCounts edges = count_edges(m);
    EXPECT_EQ(edges.boundary, size_t(16 * n));
    EXPECT_EQ(edges.nonmanifold, 0u);
}

// Y-up, height `size` centred on y = 0: the bottom (z = 0 in the data) at -size/2 with normal -Y,
// the knob's top (z = 3.15) at +size/2 with normal +Y. The handle's outermost point is the patch
// corner (-3, 0, 1.8), so min x = -3 * size/3.15; the spout points +X.
TEST(Teapot, IsYUpWithHeightSizeAndSpoutTowardPlusX) {
    const double size = 2, scale = size / 3.15;
    const Mesh m = make_teapot({size, 8});
    dvec3 lo(1e9), hi(-1e9);
    size_t top = 0, bottom = 0, left = 0, right = 0;
    for (size_t v = 0; v < m.positions.size(); ++v) {
        const dvec3 p = m.positions[v];
        if (p.y > m.positions[top].y) top = v;
        if (p.y < m.positions[bottom].y) bottom = v;
        if (p.x < m.positions[left].x) left = v;
        if (p.x > m.positions[right].x) right = v;
        lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    EXPECT_NEAR(hi.y, size / 2, eps);
    EXPECT_NEAR(lo.y, -size / 2, eps);
    EXPECT_VEC_NEAR(m.positions[top], dvec3(0, size / 2, 0), eps);
    EXPECT_VEC_NEAR(m.normals[top], dvec3(0, 1, 0), eps);
    EXPECT_VEC_NEAR(m.positions[bottom], dvec3(0, -size / 2, 0), eps);
    EXPECT_VEC_NEAR(m.normals[bottom], dvec3(0, -1, 0), eps);
    EXPECT_NEAR(lo.x, -3 * scale, eps);
    EXPECT_VEC_NEAR(m.positions[left], dvec3(-3, 1.8, 0) * scale - dvec3(0, size / 2, 0), eps);
    EXPECT_GT(hi.x, 3 * scale);         // the spout reaches further than the handle
    EXPECT_GT(m.positions[right].y, 0); // its tip is at z = 2.4 > 3.15/2
    // The teapot is symmetric in the data's y, which becomes our z.
    EXPECT_NEAR(lo.z, -hi.z, eps);
}

// Patch-derivative normals must be on the front of the faces they touch, including at the
// collapsed poles.
TEST(Teapot, VertexNormalsAreOnTheFrontOfTheirFaces) {
    const Mesh m = make_teapot({1, 8});
    for (size_t f = 0; f < m.face_count(); ++f) {
        const dvec3 n = face_normal(m, f);
        ASSERT_TRUE(is_unit(n)) << "face " << f;
        for (uint32_t v : face(m, f)) EXPECT_GT(glm::dot(n, m.normals[v]), 0) << "face " << f << " vertex " << v;
    }
}

TEST(Teapot, AveragedNormalsAreFiniteAcrossPolesAndSeams) {
    const Mesh m = with_normals(make_teapot({1, 4}), NormalMode::average, 0);
    expect_unit_normals(m);
    const Mesh creased = with_normals(make_teapot({1, 4}), NormalMode::average, 30);
    expect_unit_normals(creased);
}

// ---------------------------------------------------------------------------------------------
// Area lights

Light rect_light(int nu, int nv, SamplePattern pattern) {
    Light l;
    l.type = LightType::area;
    l.area_shape = AreaShape::rect;
    l.center = {1, 2, 3};
    l.u = {2, 0, 0};
    l.v = {0, 0, 1};
    l.samples_u = nu;
    l.samples_v = nv;
    l.pattern = pattern;
    return l;
}

// 2 x 2 cells of a 2 x 1 rectangle: centres at +-1/4 of u and +-1/4 of v, rows along u.
TEST(AreaLight, AreaGridSamplesAreCellCentres) {
    const std::vector<dvec3> s = area_light_samples(rect_light(2, 2, SamplePattern::grid));
    ASSERT_EQ(s.size(), 4u);
    EXPECT_VEC_NEAR(s[0], dvec3(0.5, 2, 2.75), eps);
    EXPECT_VEC_NEAR(s[1], dvec3(1.5, 2, 2.75), eps);
    EXPECT_VEC_NEAR(s[2], dvec3(0.5, 2, 3.25), eps);
    EXPECT_VEC_NEAR(s[3], dvec3(1.5, 2, 3.25), eps);
}

TEST(AreaLight, CornersPatternIncludesCorners) {
    const std::vector<dvec3> s = area_light_samples(rect_light(3, 2, SamplePattern::corners));
    ASSERT_EQ(s.size(), 6u);
    // centre +- u/2 +- v/2 and the middles of the two u edges.
    const dvec3 expected[6] = {{0, 2, 2.5}, {1, 2, 2.5}, {2, 2, 2.5}, {0, 2, 3.5}, {1, 2, 3.5}, {2, 2, 3.5}};
    for (int k = 0; k < 6; ++k) EXPECT_VEC_NEAR(s[k], expected[k], eps) << k;
}

TEST(AreaLight, CornersAxisWithOneSampleSitsAtTheCentre) {
    const std::vector<dvec3> one = area_light_samples(rect_light(1, 1, SamplePattern::corners));
    ASSERT_EQ(one.size(), 1u);
    EXPECT_VEC_NEAR(one[0], dvec3(1, 2, 3), eps);
    const std::vector<dvec3> column = area_light_samples(rect_light(1, 3, SamplePattern::corners));
    ASSERT_EQ(column.size(), 3u);
    EXPECT_VEC_NEAR(column[0], dvec3(1, 2, 2.5), eps);
    EXPECT_VEC_NEAR(column[1], dvec3(1, 2, 3), eps);
    EXPECT_VEC_NEAR(column[2], dvec3(1, 2, 3.5), eps);
}

// Segment u = (4,0,0) at the origin in 4 pieces: centres at x = -1.5, -0.5, 0.5, 1.5; the
// corners pattern puts the ends at +-2 and spaces them 4/3 apart.
TEST(AreaLight, LineSamplesSplitTheSegmentEqually) {
    Light l;
    l.area_shape = AreaShape::line;
    l.u = {4, 0, 0};
    l.samples_u = 4;
    l.samples_v = 7; // unused by a line
    ASSERT_EQ(area_light_sample_count(l), 4);
    std::vector<dvec3> s = area_light_samples(l);
    for (int i = 0; i < 4; ++i) EXPECT_VEC_NEAR(s[i], dvec3(-1.5 + i, 0, 0), eps);
    l.pattern = SamplePattern::corners;
    s = area_light_samples(l);
    for (int i = 0; i < 4; ++i) EXPECT_VEC_NEAR(s[i], dvec3(-2 + 4.0 * i / 3, 0, 0), eps);
    EXPECT_EQ(area_light_samples(l, 5).size(), 5u);
}

// Shirley-Chiu maps a square point with |a| = |b| to radius |a| on the diagonal through it, i.e.
// to (a, b)/sqrt(2): the 2x2 cell centres (+-1/2, +-1/2) land on (+-sqrt(2)/4, +-sqrt(2)/4), and
// the square's corners on the rim at (+-1, +-1)/sqrt(2).
TEST(AreaLight, DiskGridUsesTheConcentricMap) {
    Light l;
    l.area_shape = AreaShape::disk;
    l.center = {0, 1, 0};
    l.u = {1, 0, 0};
    l.v = {0, 0, 1};
    l.samples_u = 2;
    l.samples_v = 2;
    const double q = std::sqrt(2.0) / 4;
    std::vector<dvec3> s = area_light_samples(l);
    ASSERT_EQ(s.size(), 4u);
    EXPECT_VEC_NEAR(s[0], dvec3(-q, 1, -q), eps);
    EXPECT_VEC_NEAR(s[1], dvec3(q, 1, -q), eps);
    EXPECT_VEC_NEAR(s[2], dvec3(-q, 1, q), eps);
    EXPECT_VEC_NEAR(s[3], dvec3(q, 1, q), eps);
    l.pattern = SamplePattern::corners;
    s = area_light_samples(l);
    EXPECT_VEC_NEAR(s[3], dvec3(2 * q, 1, 2 * q), eps);
    l.pattern = SamplePattern::grid;
    l.samples_u = 5;
    l.samples_v = 5;
    s = area_light_samples(l);
    EXPECT_VEC_NEAR(s[12], dvec3(0, 1, 0), eps); // the middle cell maps to the centre
    for (const dvec3& p : s) EXPECT_LE(glm::length(p - l.center), 1 + eps);
}

// R2: point n = frac(1/2 + n (1/g, 1/g^2)), g the real root of g^3 = g + 1 (Cardano).
TEST(AreaLight, LowDiscrepancyIsDeterministic) {
    Light l = rect_light(4, 2, SamplePattern::low_discrepancy);
    const std::vector<dvec3> a = area_light_samples(l), b = area_light_samples(l);
    ASSERT_EQ(a.size(), 8u);
    EXPECT_EQ(a, b);
    const double r = std::sqrt(69.0);
    const double g = std::cbrt((9 + r) / 18) + std::cbrt((9 - r) / 18);
    ASSERT_NEAR(g * g * g, g + 1, 1e-12);
    for (int n = 0; n < 8; ++n) {
        const double x = 0.5 + n / g, y = 0.5 + n / (g * g);
        const dvec3 expected = l.center + (x - std::floor(x) - 0.5) * l.u + (y - std::floor(y) - 0.5) * l.v;
        EXPECT_VEC_NEAR(a[n], expected, 1e-9) << n;
    }
    EXPECT_VEC_NEAR(a[0], l.center, eps);
    std::set<Key> distinct;
    for (const dvec3& p : a) distinct.insert(key(p));
    EXPECT_EQ(distinct.size(), a.size());
    EXPECT_EQ(area_light_samples(l, 7).size(), 7u); // an override is used exactly
}

// |u| : |v| = 4 : 1 with 16 samples: nu = round(sqrt(16 * 4)) = 8, nv = round(16/8) = 2.
TEST(AreaLight, OverrideCountKeepsTheRectAspect) {
    Light l = rect_light(3, 3, SamplePattern::grid);
    l.u = {4, 0, 0};
    EXPECT_EQ(area_light_sample_count(l, 16), 16);
    const std::vector<dvec3> s = area_light_samples(l, 16);
    ASSERT_EQ(s.size(), 16u);
    for (int i = 0; i < 8; ++i) EXPECT_VEC_NEAR(s[i], dvec3(1 + 4 * ((i + 0.5) / 8 - 0.5), 2, 2.75), eps);
    EXPECT_EQ(area_light_sample_count(l, 0), 9);
    EXPECT_EQ(area_light_sample_count(l, -3), 9);
}

TEST(AreaLight, SampleCountMatchesSamplesForEveryShapeAndPattern) {
    for (AreaShape shape : {AreaShape::rect, AreaShape::disk, AreaShape::line})
        for (SamplePattern pattern : {SamplePattern::grid, SamplePattern::corners, SamplePattern::low_discrepancy})
            for (int override_count : {0, 1, 5, 12}) {
                Light l = rect_light(3, 2, pattern);
                l.area_shape = shape;
                const std::vector<dvec3> s = area_light_samples(l, override_count);
                EXPECT_EQ(int(s.size()), area_light_sample_count(l, override_count));
                EXPECT_GE(s.size(), 1u);
                for (const dvec3& p : s) EXPECT_TRUE(std::isfinite(p.x + p.y + p.z));
            }
    Light degenerate = rect_light(0, -2, SamplePattern::grid);
    EXPECT_EQ(area_light_samples(degenerate).size(), 1u);
}

// ---------------------------------------------------------------------------------------------
// World

Object object_of(Shape shape, dmat4 transform = dmat4(1), NormalMode mode = NormalMode::automatic) {
    Object o;
    o.shape = std::move(shape);
    o.transform = transform;
    o.normals = mode;
    return o;
}

// Triangle in the plane x + y = 1 with normal (1,1,0)/sqrt(2). Scaling x by 2 moves it to the
// plane x/2 + y = 1, normal (1/2, 1, 0) -> (1, 2, 0)/sqrt(5), which is what the inverse
// transpose diag(1/2, 1, 1) gives.
TEST(World, ScaleTransformsNormalsByTheInverseTranspose) {
    auto tri = std::make_shared<Mesh>();
    tri->positions = {{1, 0, 0}, {0, 1, 0}, {1, 0, 1}};
    tri->normals.assign(3, glm::normalize(dvec3(1, 1, 0)));
    tri->add_face({0, 1, 2});
    Scene scene;
    scene.objects.push_back(object_of(MeshShape{tri, "tri"}, glm::scale(dmat4(1), dvec3(2, 1, 1))));
    const WorldMesh w = build_world(scene);
    ASSERT_EQ(w.positions.size(), 3u);
    EXPECT_VEC_NEAR(w.positions[0], dvec3(2, 0, 0), eps);
    EXPECT_VEC_NEAR(w.positions[2], dvec3(2, 0, 1), eps);
    for (const dvec3& n : w.normals) EXPECT_VEC_NEAR(n, dvec3(1, 2, 0) / std::sqrt(5.0), eps);
    EXPECT_VEC_NEAR(w.face_normals[0], dvec3(1, 2, 0) / std::sqrt(5.0), eps);
    EXPECT_VEC_NEAR(w.face_centroids[0], dvec3(4, 1, 1) / 3.0, eps);
}

// An ellipsoid (rotated, stretched, moved) is convex, so every face must face away from its
// centre, and every vertex normal must be unit and on the front of its faces.
TEST(World, WorldTransformKeepsNormalsUnitAndFront) {
    const dvec3 t(3, -1, 2);
    dmat4 m = glm::translate(dmat4(1), t);
    m = glm::rotate(m, 0.7, glm::normalize(dvec3(1, 2, 3)));
    m = glm::scale(m, dvec3(3, 0.5, 1.5));
    Scene scene;
    scene.objects.push_back(object_of(SphereShape{1, 16, 8}, m));
    const WorldMesh w = build_world(scene);
    for (const dvec3& n : w.normals) EXPECT_TRUE(is_unit(n));
    for (size_t f = 0; f < w.face_count(); ++f) {
        EXPECT_GT(glm::dot(w.face_normals[f], w.face_centroids[f] - t), 0) << f;
        for (uint32_t k = w.face_offsets[f]; k < w.face_offsets[f + 1]; ++k)
            EXPECT_GT(glm::dot(w.face_normals[f], w.normals[w.face_indices[k]]), 0) << f;
    }
}

// A mirror (det < 0) would turn the faces inside out; the builder reverses their winding and
// keeps the first vertex first, so the cube still faces outward with outward normals.
TEST(World, MirrorTransformReversesWindingToStayFront) {
    for (NormalMode mode : {NormalMode::automatic, NormalMode::average}) {
        Scene scene;
        scene.objects.push_back(object_of(CubeShape{1, 1}, glm::scale(dmat4(1), dvec3(-1, 1, 1)), mode));
        const WorldMesh w = build_world(scene);
        const Mesh local = with_normals(make_cube({1, 1}), mode == NormalMode::automatic ? NormalMode::face : mode, 0);
        for (size_t f = 0; f < w.face_count(); ++f) {
            EXPECT_GT(glm::dot(w.face_normals[f], w.face_centroids[f]), 0) << f;
            EXPECT_EQ(w.face_indices[w.face_offsets[f]], local.face_indices[local.face_offsets[f]]);
            for (uint32_t k = w.face_offsets[f]; k < w.face_offsets[f + 1]; ++k)
                EXPECT_GT(glm::dot(w.face_normals[f], w.normals[w.face_indices[k]]), 0) << f;
        }
    }
}

TEST(World, CubeAndZigzagWithAutomaticNormalsShowTheirFacets) {
    Scene scene;
    scene.objects.push_back(object_of(CubeShape{1, 1}));
    scene.objects.push_back(object_of(ZigzagShape{4, 1, 0.5, 3}));
    const WorldMesh w = build_world(scene);
    EXPECT_EQ(w.positions.size(), 24u + 4u * 4u); // 4 zig-zag faces of 4 own vertices
    for (size_t f = 0; f < w.face_count(); ++f)
        for (uint32_t k = w.face_offsets[f]; k < w.face_offsets[f + 1]; ++k)
            EXPECT_VEC_NEAR(w.normals[w.face_indices[k]], w.face_normals[f], eps);
}

// Fan triangulation: a quad gives 2 triangles, an 8-gon cap 6: a capped 8-segment cylinder has
// 8 * 2 + 2 * 6 = 28, each (v0, vi, vi+1) of its face.
TEST(World, FanTriangulatesEveryFace) {
    Scene scene;
    scene.objects.push_back(object_of(CylinderShape{0.5, 1, 8, true}));
    const WorldMesh w = build_world(scene);
    ASSERT_EQ(w.face_count(), 10u);
    ASSERT_EQ(w.triangle_count(), 28u);
    ASSERT_EQ(w.triangles.size(), 3 * w.triangle_count());
    size_t t = 0;
    for (size_t f = 0; f < w.face_count(); ++f) {
        const uint32_t* v = w.face_indices.data() + w.face_offsets[f];
        for (uint32_t i = 1; i + 1 < w.face_offsets[f + 1] - w.face_offsets[f]; ++i, ++t) {
            EXPECT_EQ(w.triangle_faces[t], f);
            EXPECT_EQ(w.triangles[3 * t], v[0]);
            EXPECT_EQ(w.triangles[3 * t + 1], v[i]);
            EXPECT_EQ(w.triangles[3 * t + 2], v[i + 1]);
        }
    }
    EXPECT_EQ(t, w.triangle_count());
}

TEST(World, ConcatenatesObjectsWithTheirMaterialsAndTints) {
    auto tri = std::make_shared<Mesh>();
    tri->positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    tri->colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tri->add_face({0, 1, 2});
    Scene scene;
    scene.objects.push_back(object_of(DiskShape{1, 4}));
    scene.objects.push_back(object_of(MeshShape{tri, "tri"}, glm::translate(dmat4(1), dvec3(0, 0, 5))));
    scene.objects[1].material = 3;
    scene.objects.push_back(object_of(MeshShape{nullptr, "missing"})); // contributes nothing
    const WorldMesh w = build_world(scene);
    ASSERT_EQ(w.positions.size(), 5u + 3u);
    ASSERT_EQ(w.face_count(), 4u + 1u);
    for (size_t v = 0; v < 5; ++v) {
        EXPECT_EQ(w.tints[v], dvec3(1));
        EXPECT_EQ(w.materials[v], 0u);
    }
    EXPECT_EQ(w.tints[6], dvec3(0, 1, 0));
    EXPECT_EQ(w.materials[6], 3u);
    EXPECT_VEC_NEAR(w.positions[6], dvec3(1, 0, 5), eps);
    EXPECT_VEC_NEAR(w.normals[6], dvec3(0, 0, 1), eps); // no normals in the mesh: averaged
    EXPECT_EQ(w.face_indices[w.face_offsets[4]], 5u);   // indices offset by the disk's 5 vertices
    EXPECT_EQ(w.face_objects[4], 1u);
    EXPECT_EQ(w.face_materials[4], 3u);
    EXPECT_EQ(w.face_objects[0], 0u);
}

// Flattening a sphere (scale y by 0) leaves a singular matrix; normals still come out unit and
// finite, and degenerate faces get +Y.
TEST(World, SingularTransformStillGivesUnitNormals) {
    Scene scene;
    scene.objects.push_back(object_of(SphereShape{1, 8, 4}, glm::scale(dmat4(1), dvec3(1, 0, 1))));
    const WorldMesh w = build_world(scene);
    for (const dvec3& n : w.normals) EXPECT_TRUE(is_unit(n));
    for (const dvec3& n : w.face_normals) EXPECT_TRUE(is_unit(n));
}

TEST(World, EmptySceneGivesEmptyWorld) {
    const WorldMesh w = build_world(Scene{});
    EXPECT_EQ(w.face_count(), 0u);
    EXPECT_EQ(w.triangle_count(), 0u);
    EXPECT_TRUE(w.positions.empty());
}

} // namespace
} // namespace glint
