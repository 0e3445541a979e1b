// Model files: the shared glTF samples, the KHR_lights_punctual mapping evaluated on a plane, node
// transforms, strips and fans, OBJ polygons and materials, and the file-access rules. The CLI's
// side of bad input (exit code 65, message, no output) is tests/model_cli_test.cpp.
#include "io/model.h"
#include "io/model_scene.h"
#include "io/scene_file.h"
#include "io/scene_json.h"
#include "scene/camera.h"
#include "model/lighting.h"
#include "model/punctual.h"
#include "scene/normals.h"

#include "model_test_files.h"
#include "test_util.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

namespace glint {
namespace {

namespace fs = std::filesystem;
constexpr double pi = 3.14159265358979323846;
// KHR_lights_punctual's red lights in LightsPoint and LightsSpot: color 0.8, intensity 450 cd,
// divided by pi so that Kd * Id * N.L is a PBR viewer's albedo/pi * E (scene-format.md).
constexpr double red_id = 0.8 * 450 / pi;

fs::path sample(const std::string& name) {
    return fs::path(test::source_path("tests/data/gltf")) / name / (name + ".gltf");
}

Model load_ok(const fs::path& p, const ModelOptions& options = {}) {
    Result<Model> m = load_model(p, options);
    if (!m) {
        ADD_FAILURE() << m.error().message;
        return {};
    }
    return std::move(m).value();
}

const Mesh& mesh_of(const Object& o) { return *std::get<MeshShape>(o.shape).mesh; }

void expect_vec3(dvec3 a, dvec3 b, double tol = 1e-6) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

// A folder in the build tree for files this test writes.
fs::path scratch(const std::string& name) {
    fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-output" / ("model-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string error_of(const fs::path& p) {
    Result<Model> m = load_model(p);
    if (m) {
        ADD_FAILURE() << "expected an error for " << p;
        return "";
    }
    EXPECT_EQ(m.error().kind, ErrorKind::input);
    return m.error().message;
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

// ---------------------------------------------------------------------------------------------
// The shared samples

TEST(ModelLoading, EverySharedGltfSampleLoadsWithoutWarnings) {
    for (const char* name : {"Box", "BoxVertexColors", "Triangle", "SimpleMeshes", "LightsPoint", "LightsSpot"}) {
        Model m = load_ok(sample(name));
        EXPECT_FALSE(m.objects.empty()) << name;
        EXPECT_TRUE(m.warnings.empty()) << name << ": " << (m.warnings.empty() ? "" : m.warnings[0]);
        for (const Object& o : m.objects) {
            EXPECT_LT(o.material, m.materials.size()) << name;
            EXPECT_GT(mesh_of(o).face_count(), 0u) << name;
        }
        Result<Scene> s = scene_from_model(m, sample(name));
        ASSERT_TRUE(s.ok()) << name << ": " << s.error().message;
    }
}

TEST(ModelLoading, BoxAppliesItsNodeMatrixAndMapsItsMaterial) {
    Model m = load_ok(sample("Box"));
    ASSERT_EQ(m.objects.size(), 1u);
    const Object& o = m.objects[0];
    EXPECT_EQ(mesh_of(o).face_count(), 12u);
    EXPECT_EQ(mesh_of(o).normals.size(), mesh_of(o).positions.size());
    EXPECT_EQ(o.normals, NormalMode::automatic);
    // The root's matrix turns +Y into -Z (columns [1,0,0], [0,0,-1], [0,1,0]); the child's is identity.
    expect_vec3(dvec3(o.transform * glm::dvec4(0, 1, 0, 0)), dvec3(0, 0, -1));
    expect_vec3(dvec3(o.transform * glm::dvec4(0, 0, 1, 0)), dvec3(0, 1, 0));
    expect_vec3(m.bounds_min, dvec3(-0.5), 1e-6);
    expect_vec3(m.bounds_max, dvec3(0.5), 1e-6);
    // baseColorFactor [0.8, 0, 0]; metallic and roughness absent, so glTF's defaults: 1 and 1.
    const Material& mat = m.materials[o.material];
    expect_vec3(mat.kd, dvec3(0.8, 0, 0), 1e-6);
    expect_vec3(mat.ka, mat.kd);
    expect_vec3(mat.ks, mat.kd);   // fully metallic: the base colour
    EXPECT_EQ(mat.shininess, 1.0); // 2/1^4 - 2 = 0, clamped to 1
}

TEST(ModelLoading, BoxVertexColorsBecomeMeshColors) {
    Model m = load_ok(sample("BoxVertexColors"));
    ASSERT_EQ(m.objects.size(), 1u);
    const Mesh& mesh = mesh_of(m.objects[0]);
    ASSERT_EQ(mesh.colors.size(), mesh.positions.size());
    for (const dvec3& c : mesh.colors) {
        for (int i = 0; i < 3; ++i) {
            EXPECT_GE(c[i], 0.0);
            EXPECT_LE(c[i], 1.0);
        }
    }
    // No material: glint's default (kd 0.8), not glTF's fully metallic one.
    expect_vec3(m.materials[m.objects[0].material].kd, dvec3(0.8));
}

TEST(ModelLoading, TriangleWithoutNormalsGetsFaceNormals) {
    Model m = load_ok(sample("Triangle"));
    ASSERT_EQ(m.objects.size(), 1u);
    const Object& o = m.objects[0];
    EXPECT_TRUE(mesh_of(o).normals.empty());
    EXPECT_EQ(o.normals, NormalMode::face);
    Mesh lit = with_normals(mesh_of(o), o.normals, o.crease_deg);
    ASSERT_EQ(lit.normals.size(), 3u);
    for (const dvec3& n : lit.normals) expect_vec3(n, dvec3(0, 0, 1));
}

TEST(ModelLoading, SimpleMeshesTwoNodesShareOneMesh) {
    Model m = load_ok(sample("SimpleMeshes"));
    ASSERT_EQ(m.objects.size(), 2u);
    EXPECT_EQ(std::get<MeshShape>(m.objects[0].shape).mesh, std::get<MeshShape>(m.objects[1].shape).mesh);
    expect_vec3(dvec3(m.objects[0].transform[3]), dvec3(0, 0, 0));
    expect_vec3(dvec3(m.objects[1].transform[3]), dvec3(1, 0, 0));
    expect_vec3(m.bounds_max, dvec3(2, 1, 0));
}

// ---------------------------------------------------------------------------------------------
// KHR_lights_punctual, evaluated with the model's own functions on the samples' plane (y = 0,
// normal +Y): a material that only reflects diffusely (kd 1) shows color * intensity * cos / D^2
// times the window and the cone.

Material diffuse_only() {
    Material m;
    m.ka = dvec3(0);
    m.kd = dvec3(1);
    m.ks = dvec3(0);
    return m;
}

dvec3 on_plane(const Light& light, dvec3 p) {
    std::vector<PunctualLight> lights = punctual_lights({light});
    EXPECT_EQ(lights.size(), 1u);
    return light_contribution(lights[0], diffuse_only(), p, dvec3(0, 1, 0), dvec3(0, 1, 0), {});
}

TEST(ModelLoading, PointLightsAreInverseSquareWithTheRangeWindow) {
    Model m = load_ok(sample("LightsPoint"));
    ASSERT_EQ(m.lights.size(), 3u);
    const Light& red = m.lights[0];
    EXPECT_EQ(red.type, LightType::point);
    expect_vec3(red.position, dvec3(2, 1, 0));
    expect_vec3(red.diffuse, dvec3(red_id, 0, 0), 1e-12);
    expect_vec3(red.specular, red.diffuse);
    expect_vec3(red.ambient, dvec3(0));
    expect_vec3(red.attenuation, dvec3(0, 0, 1));
    EXPECT_EQ(red.range, 10);
    EXPECT_EQ(m.lights[1].type, LightType::point);
    expect_vec3(m.lights[1].diffuse, dvec3(0, red_id, 0), 1e-12);

    // Straight below at D = 1: Id times the window (1 - (1/10)^4)^2.
    expect_vec3(on_plane(red, dvec3(2, 0, 0)), dvec3(red_id * std::pow(1 - 1e-4, 2), 0, 0), 1e-9);
    // At D = 5 along the plane: cos = 1/5, window (1 - (5/10)^4)^2.
    double x = std::sqrt(24.0);
    double window = std::pow(1 - std::pow(0.5, 4), 2);
    expect_vec3(on_plane(red, dvec3(2 + x, 0, 0)), dvec3(red_id * (1 / 5.0) / 25 * window, 0, 0), 1e-9);
    // At the range and beyond: nothing.
    double at_range = std::sqrt(99.0);
    expect_vec3(on_plane(red, dvec3(2 + at_range, 0, 0)), dvec3(0), 1e-12);
    expect_vec3(on_plane(red, dvec3(2 + at_range + 1, 0, 0)), dvec3(0), 1e-12);
    // Just inside the range the window is small but positive.
    EXPECT_GT(on_plane(red, dvec3(2 + std::sqrt(9.9 * 9.9 - 1), 0, 0)).x, 0.0);
}

TEST(ModelLoading, SpotConeEdgesAreWhereTheSpecPutsThem) {
    Model m = load_ok(sample("LightsSpot"));
    ASSERT_EQ(m.lights.size(), 3u);
    const Light& red = m.lights[0];
    const double inner = 0.31415927098036533, outer = 0.5235987901687622;
    EXPECT_EQ(red.type, LightType::spot);
    EXPECT_EQ(red.spot_form, SpotForm::smooth);
    EXPECT_NEAR(red.inner_cone_deg, inner * 180 / pi, 1e-9);
    EXPECT_NEAR(red.outer_cone_deg, outer * 180 / pi, 1e-9);
    expect_vec3(red.position, dvec3(2, 5, 0));
    expect_vec3(red.direction, dvec3(0, -1, 0)); // the node's -Z after its -90 degree turn about X
    EXPECT_EQ(red.range, 0);                     // absent: no window
    EXPECT_EQ(m.lights[2].range, 40);

    // A point on the plane seen from the light at angle g off the axis.
    auto at_angle = [&](double g) {
        dvec3 p(2 + 5 * std::tan(g), 0, 0);
        double d = 5 / std::cos(g);
        return on_plane(red, p).x / (red_id * std::cos(g) / (d * d)); // the cone factor alone
    };
    EXPECT_NEAR(at_angle(0), 1, 1e-9);
    EXPECT_NEAR(at_angle(inner - 1e-3), 1, 1e-9);
    EXPECT_NEAR(at_angle(inner), 1, 1e-6);
    EXPECT_LT(at_angle(inner + 0.02), 1);
    EXPECT_GT(at_angle(outer - 0.02), 0);
    EXPECT_NEAR(at_angle(outer), 0, 1e-6);
    EXPECT_EQ(at_angle(outer + 1e-3), 0);
    double g = 0.5 * (inner + outer);
    double t = (std::cos(g) - std::cos(outer)) / (std::cos(inner) - std::cos(outer));
    EXPECT_NEAR(at_angle(g), t * t, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Generated glTF: transforms, modes, GLB, cameras

TEST(ModelLoading, NodeHierarchyComposesTranslationRotationScale) {
    test::GltfBuilder b;
    b.triangle();
    // Parent: translate (1,2,3), scale 2; child: 90 degrees about Z; the mesh on the child.
    double s = std::sqrt(0.5);
    b.doc["nodes"] = {{{"translation", {1, 2, 3}}, {"scale", {2, 2, 2}}, {"children", {1}}},
                      {{"rotation", {0, 0, s, s}}, {"mesh", 0}}};
    fs::path p = scratch("trs") / "trs.gltf";
    test::write_file(p, b.gltf());
    Model m = load_ok(p);
    ASSERT_EQ(m.objects.size(), 1u);
    // (1,0,0) turns to (0,1,0), doubles, moves: (1, 4, 3).
    expect_vec3(dvec3(m.objects[0].transform * glm::dvec4(1, 0, 0, 1)), dvec3(1, 4, 3), 1e-9);
    expect_vec3(m.bounds_min, dvec3(-1, 2, 3), 1e-9);
    expect_vec3(m.bounds_max, dvec3(1, 4, 3), 1e-9);
}

TEST(ModelLoading, StripsAndFansBecomeTrianglesWithTheirWinding) {
    for (int mode : {5, 6}) {
        test::GltfBuilder b;
        // A unit square in XY facing +Z, non-indexed: strip order 0 1 3 2, fan order 0 1 2 3.
        std::vector<float> strip = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
        std::vector<float> fan = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
        int p = b.positions(mode == 5 ? strip : fan);
        b.single_mesh({{"attributes", {{"POSITION", p}}}, {"mode", mode}});
        fs::path file = scratch("mode" + std::to_string(mode)) / "m.gltf";
        test::write_file(file, b.gltf());
        Model m = load_ok(file);
        ASSERT_EQ(m.objects.size(), 1u);
        const Mesh& mesh = mesh_of(m.objects[0]);
        ASSERT_EQ(mesh.face_count(), 2u) << mode;
        for (size_t f = 0; f < 2; ++f) expect_vec3(face_normal(mesh, f), dvec3(0, 0, 1));
    }
}

TEST(ModelLoading, BinaryGltfLoadsFromItsBinChunk) {
    test::GltfBuilder b;
    b.triangle();
    fs::path p = scratch("glb") / "t.glb";
    test::write_file(p, b.glb());
    Model m = load_ok(p);
    ASSERT_EQ(m.objects.size(), 1u);
    EXPECT_EQ(mesh_of(m.objects[0]).face_count(), 1u);
}

TEST(ModelLoading, UsesTheFirstPlacedCameraOrTheOneAskedFor) {
    test::GltfBuilder b;
    b.triangle();
    b.doc["cameras"] = {
        {{"type", "perspective"}, {"name", "front"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"zfar", 50}}}},
        {{"type", "orthographic"},
         {"name", "ortho"},
         {"orthographic", {{"xmag", 3}, {"ymag", 2}, {"znear", 0}, {"zfar", 10}}}},
        {{"type", "perspective"}, {"name", "side"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.2}}}}};
    b.doc["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 5}}});
    b.doc["nodes"].push_back(
        {{"camera", 1}, {"translation", {0, 4, 0}}, {"rotation", {-std::sqrt(0.5), 0, 0, std::sqrt(0.5)}}});
    b.doc["nodes"].push_back(
        {{"camera", 2}, {"translation", {5, 0, 0}}, {"rotation", {0, std::sqrt(0.5), 0, std::sqrt(0.5)}}});
    b.doc["scenes"][0]["nodes"] = {0, 1, 2, 3};
    fs::path p = scratch("cameras") / "c.gltf";
    test::write_file(p, b.gltf());

    Model m = load_ok(p);
    ASSERT_TRUE(m.camera);
    expect_vec3(m.camera->eye, dvec3(0, 0, 5));
    EXPECT_EQ(m.camera->projection, Projection::perspective);
    EXPECT_NEAR(m.camera->fov_y_deg, 0.5 * 180 / pi, 1e-9);
    EXPECT_EQ(m.camera->far_plane, 50);
    EXPECT_TRUE(m.warnings.empty()) << m.warnings[0];

    ModelOptions side;
    side.camera_name = "side";
    Model s = load_ok(p, side);
    ASSERT_TRUE(s.camera);
    expect_vec3(s.camera->eye, dvec3(5, 0, 0));
    expect_vec3(glm::normalize(s.camera->target - s.camera->eye), dvec3(-1, 0, 0)); // -Z turned about +Y
    EXPECT_GT(s.camera->far_plane, s.camera->near_plane); // infinite zfar: a finite far around the model

    // Orthographic: placed like any camera (here looking straight down), ymag kept, xmag left to
    // the image's aspect, znear 0 allowed.
    ModelOptions ortho;
    ortho.camera_index = 1;
    Model o = load_ok(p, ortho);
    ASSERT_TRUE(o.camera);
    EXPECT_EQ(o.camera->projection, Projection::orthographic);
    expect_vec3(o.camera->eye, dvec3(0, 4, 0));
    expect_vec3(glm::normalize(o.camera->target - o.camera->eye), dvec3(0, -1, 0));
    EXPECT_EQ(o.camera->ymag, 2);
    EXPECT_EQ(o.camera->xmag, 0);
    EXPECT_EQ(o.camera->near_plane, 0);
    EXPECT_EQ(o.camera->far_plane, 10);

    ModelOptions missing;
    missing.camera_name = "top";
    Result<Model> r = load_model(p, missing);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(Contains(r.error().message, "no camera is named \"top\""));
}

TEST(ModelLoading, OrthographicCameraFieldsAreCheckedByName) {
    struct Case {
        nlohmann::json ortho;
        const char* message;
    } cases[] = {
        {{{"xmag", 0}, {"ymag", 1}, {"znear", 0}, {"zfar", 10}},
         "cameras[0].orthographic.xmag: must be finite and not 0"},
        {{{"xmag", 1}, {"ymag", 0}, {"znear", 0}, {"zfar", 10}},
         "cameras[0].orthographic.ymag: must be finite and not 0"},
        {{{"xmag", 1}, {"ymag", 1}, {"znear", -1}, {"zfar", 10}}, "cameras[0].orthographic.znear: must be >= 0"},
        {{{"xmag", 1}, {"ymag", 1}, {"znear", 2}, {"zfar", 1}},
         "cameras[0].orthographic.zfar: must be finite and > znear"},
    };
    for (const Case& c : cases) {
        test::GltfBuilder b;
        b.triangle();
        b.doc["cameras"] = {{{"type", "orthographic"}, {"orthographic", c.ortho}}};
        b.doc["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 5}}});
        b.doc["scenes"][0]["nodes"] = {0, 1};
        fs::path p = scratch("ortho-bad") / "c.gltf";
        test::write_file(p, b.gltf());
        EXPECT_TRUE(Contains(error_of(p), c.message)) << c.message;
    }
}

// A triangle whose third vertex a sparse accessor moves from (0, 1, 0) to (0, 2, 0.5), and the
// same triangle written only as substitutions over zeros (no bufferView).
TEST(ModelLoading, SparseAccessorsMoveTheVerticesTheyName) {
    test::GltfBuilder b;
    b.triangle();
    int indices = b.view(std::vector<uint8_t>{2});
    int values = b.view(std::vector<float>{0, 2, 0.5f});
    b.doc["accessors"][0]["sparse"] = {{"count", 1},
                                       {"indices", {{"bufferView", indices}, {"componentType", 5121}}},
                                       {"values", {{"bufferView", values}}}};
    fs::path p = scratch("sparse") / "moved.gltf";
    test::write_file(p, b.gltf());
    Model m = load_ok(p);
    ASSERT_EQ(m.objects.size(), 1u);
    const Mesh& mesh = mesh_of(m.objects[0]);
    ASSERT_EQ(mesh.positions.size(), 3u);
    expect_vec3(mesh.positions[0], dvec3(0, 0, 0), 0);
    expect_vec3(mesh.positions[1], dvec3(1, 0, 0), 0);
    expect_vec3(mesh.positions[2], dvec3(0, 2, 0.5), 0);

    test::GltfBuilder z;
    z.triangle();
    int zi = z.view(std::vector<uint16_t>{1, 2});
    int zv = z.view(std::vector<float>{3, 0, 0, 0, 3, 0});
    z.doc["accessors"][0].erase("bufferView");
    z.doc["accessors"][0]["sparse"] = {
        {"count", 2}, {"indices", {{"bufferView", zi}, {"componentType", 5123}}}, {"values", {{"bufferView", zv}}}};
    fs::path q = scratch("sparse") / "zeros.gltf";
    test::write_file(q, z.gltf());
    Model n = load_ok(q);
    ASSERT_EQ(n.objects.size(), 1u);
    const Mesh& nm = mesh_of(n.objects[0]);
    ASSERT_EQ(nm.positions.size(), 3u);
    expect_vec3(nm.positions[0], dvec3(0, 0, 0), 0);
    expect_vec3(nm.positions[1], dvec3(3, 0, 0), 0);
    expect_vec3(nm.positions[2], dvec3(0, 3, 0), 0);
}

// ClearCoat-glTF uses KHR_materials_clearcoat, which glint does not apply: one warning names it.
TEST(ModelLoading, ExtensionsItDoesNotApplyAreNamedInOneWarning) {
    fs::path clearcoat = "/usr/share/assimp/models/glTF2/ClearCoat-glTF/ClearCoatTest.gltf";
    ASSERT_TRUE(fs::exists(clearcoat)) << clearcoat << " is missing: install assimp-testmodels (scripts/test.sh does)";
    Model m = load_ok(clearcoat);
    int named = 0;
    for (const std::string& w : m.warnings)
        named += Contains(w, "extensions not applied: KHR_materials_clearcoat") ? 1 : 0;
    EXPECT_EQ(named, 1);

    // One used on an object but missing from extensionsUsed is named too, and marked; applied
    // ones (KHR_materials_emissive_strength) are not named.
    test::GltfBuilder b;
    b.triangle();
    b.doc["extensionsUsed"] = {"KHR_materials_emissive_strength", "EXT_meshopt_compression"};
    b.doc["materials"] = {{{"extensions",
                            {{"KHR_materials_emissive_strength", {{"emissiveStrength", 2}}},
                             {"KHR_materials_sheen", nlohmann::json::object()}}}}};
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    fs::path p = scratch("extensions") / "e.gltf";
    test::write_file(p, b.gltf());
    Model e = load_ok(p);
    std::string all;
    for (const std::string& w : e.warnings) all += w + "\n";
    EXPECT_TRUE(Contains(all, "extensions not applied: EXT_meshopt_compression, KHR_materials_sheen (not listed in "
                              "extensionsUsed)\n"));
    EXPECT_FALSE(Contains(all, "emissive_strength"));
}

// A scene placing one model file twice passes its warnings on once, naming the model file.
TEST(ModelLoading, SceneFilePassesAPlacedModelsWarningsOnOnce) {
    test::GltfBuilder b;
    b.triangle();
    b.doc["extensionsUsed"] = {"KHR_materials_sheen"};
    fs::path dir = scratch("scene-warnings");
    test::write_file(dir / "m.gltf", b.gltf());
    test::write_file(dir / "s.json",
                     R"({"objects": [{"mesh": "m.gltf"}, {"mesh": "m.gltf", "translate": [2, 0, 0]}]})");
    std::vector<std::string> warnings;
    Result<Scene> s = load_scene_file(dir / "s.json", LoadOptions{}, &warnings);
    ASSERT_TRUE(s.ok()) << s.error().message;
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], "m.gltf: extensions not applied: KHR_materials_sheen");
}

TEST(ModelLoading, MaterialFactorsMapToThePhongCoefficients) {
    test::GltfBuilder b;
    b.triangle();
    b.doc["materials"] = {
        {{"pbrMetallicRoughness",
          {{"baseColorFactor", {0.5, 0.25, 1.0, 1.0}}, {"metallicFactor", 0.5}, {"roughnessFactor", 0.5}}},
         {"emissiveFactor", {0.1, 0.2, 0.3}},
         {"extensions",
          {{"KHR_materials_specular", {{"specularFactor", 0.5}, {"specularColorFactor", {1, 0.5, 0}}}}}}}};
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    fs::path p = scratch("material") / "m.gltf";
    test::write_file(p, b.gltf());
    Model m = load_ok(p);
    ASSERT_EQ(m.materials.size(), 1u);
    const Material& mat = m.materials[0];
    expect_vec3(mat.kd, dvec3(0.5, 0.25, 1.0));
    expect_vec3(mat.ka, mat.kd);
    dvec3 f0 = dvec3(0.04, 0.02, 0.0) * 0.5;
    expect_vec3(mat.ks, glm::mix(f0, dvec3(0.5, 0.25, 1.0), 0.5), 1e-12);
    EXPECT_NEAR(mat.shininess, 2 / std::pow(0.5, 4) - 2, 1e-9); // 30
    expect_vec3(mat.ke, dvec3(0.1, 0.2, 0.3));
}

TEST(ModelLoading, UnappliedTexturesWarnOnceAndAreNeverRead) {
    // A normal map has no input in the lecture's model: one warning, and its (missing) image is
    // never read. The base-colour texture is applied (tests/gltf_texture_test.cpp).
    test::GltfBuilder b;
    b.triangle();
    b.doc["images"] = {{{"uri", "missing.png"}}, {{"uri", "other.png"}}};
    b.doc["textures"] = {{{"source", 0}}, {{"source", 1}}};
    b.doc["materials"] = {{{"normalTexture", {{"index", 1}}}, {"occlusionTexture", {{"index", 0}}}}};
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    fs::path p = scratch("textures") / "t.gltf";
    test::write_file(p, b.gltf());
    Model m = load_ok(p);
    ASSERT_EQ(m.warnings.size(), 1u);
    EXPECT_TRUE(Contains(m.warnings[0], "normal, occlusion")) << m.warnings[0];
    EXPECT_TRUE(m.images.empty());
}

TEST(ModelLoading, AMissingImageThatAMaterialUsesIsAnErrorNamingIt) {
    test::GltfBuilder b;
    b.triangle();
    b.doc["images"] = {{{"uri", "other.png"}}, {{"uri", "missing.png"}}};
    b.doc["textures"] = {{{"source", 1}}};
    b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    fs::path p = scratch("missing-image") / "t.gltf";
    test::write_file(p, b.gltf());
    std::string e = error_of(p);
    EXPECT_TRUE(Contains(e, p.string() + ": images[1]: cannot open \"missing.png\"")) << e;
}

// ---------------------------------------------------------------------------------------------
// Untrusted files (the CLI test covers each class end to end; these pin details)

TEST(ModelLoading, RejectsBufferUrisThatLeaveTheFolderInAnySpelling) {
    fs::path dir = scratch("uris");
    test::write_file(dir.parent_path() / "model-uris-secret.bin", std::string(36, '\0'));
    for (const char* uri :
         {"../model-uris-secret.bin", "%2e%2e/model-uris-secret.bin", "sub/../../model-uris-secret.bin", "/etc/passwd",
          "file:///etc/passwd", "http://example.com/x.bin", "C:x.bin", "a\\..\\..\\x.bin"}) {
        test::GltfBuilder b;
        b.triangle();
        b.doc["buffers"] = {{{"byteLength", 36}, {"uri", uri}}};
        fs::path p = dir / "u.gltf";
        test::write_file(p, b.gltf());
        std::string e = error_of(p);
        EXPECT_TRUE(Contains(e, p.string() + ": buffers[0].uri: ")) << uri;
    }
}

TEST(ModelLoading, RejectsABufferBehindASymbolicLinkOutOfTheFolder) {
    fs::path root = scratch("symlink");
    test::write_file(root / "outside" / "x.bin", std::string(36, '\0'));
    fs::create_directories(root / "model");
    std::error_code ec;
    fs::create_directory_symlink(root / "outside", root / "model" / "link", ec);
    ASSERT_FALSE(ec) << "cannot create a symbolic link: " << ec.message();
    test::GltfBuilder b;
    b.triangle();
    b.doc["buffers"] = {{{"byteLength", 36}, {"uri", "link/x.bin"}}};
    test::write_file(root / "model" / "m.gltf", b.gltf());
    EXPECT_TRUE(Contains(error_of(root / "model" / "m.gltf"), "buffers[0].uri: cannot open \"link/x.bin\": resolves "
                                                              "outside the model's folder through a symbolic link"));
}

TEST(ModelLoading, LoadsAnExternalBufferInsideTheFolder) {
    fs::path dir = scratch("external");
    test::GltfBuilder b;
    b.triangle();
    b.doc["buffers"] = {{{"byteLength", b.bin.size()}, {"uri", "data/tri%20angle.bin"}}};
    test::write_file(dir / "data" / "tri angle.bin", b.bin);
    test::write_file(dir / "m.gltf", b.gltf());
    Model m = load_ok(dir / "m.gltf");
    EXPECT_EQ(m.objects.size(), 1u);
}

TEST(ModelLoading, RejectsHierarchiesThatAreNotTrees) {
    test::GltfBuilder b;
    b.triangle();
    b.doc["nodes"] = {{{"children", {1}}}, {{"children", {0}}, {"mesh", 0}}};
    fs::path p = scratch("cycle") / "c.gltf";
    test::write_file(p, b.gltf());
    EXPECT_TRUE(Contains(error_of(p), "nodes[0]: is reached twice; the node hierarchy must be a tree"));
}

TEST(ModelLoading, RejectsRequiredExtensionsItDoesNotSupport) {
    test::GltfBuilder b;
    b.triangle();
    b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    fs::path p = scratch("ext") / "e.gltf";
    test::write_file(p, b.gltf());
    EXPECT_TRUE(Contains(error_of(p), "extensionsRequired[0]: the file requires extension KHR_draco_mesh_compression"));
}

TEST(ModelLoading, RejectsUnknownExtensionsAndNamesTheSupportedOnes) {
    EXPECT_TRUE(Contains(error_of("x.fbx"), "x.fbx: unsupported model file type '.fbx'; supported: .gltf, .glb"));
}

TEST(ModelLoading, SurvivesMutatedFilesWithAnAnswer) {
    // Random edits of a good file's numbers and bytes must each load or fail with an input error
    // that names the file: never crash, hang or read out of bounds (run under ASan in CI).
    fs::path dir = scratch("mutations");
    test::Rng rng(3);
    const int64_t values[] = {-1,
                              0,
                              1,
                              2,
                              3,
                              4,
                              5,
                              6,
                              7,
                              12,
                              36,
                              255,
                              5121,
                              5123,
                              5125,
                              5126,
                              65535,
                              int64_t(1) << 31,
                              int64_t(1) << 32,
                              int64_t(1) << 62};
    const char* fields[][2] = {
        {"accessors", "count"},         {"accessors", "byteOffset"},   {"accessors", "bufferView"},
        {"accessors", "componentType"}, {"bufferViews", "byteOffset"}, {"bufferViews", "byteLength"},
        {"bufferViews", "byteStride"},  {"bufferViews", "buffer"},     {"nodes", "mesh"},
        {"buffers", "byteLength"}};
    for (int round = 0; round < 300; ++round) {
        test::GltfBuilder b;
        b.triangle();
        b.doc["nodes"].push_back({{"children", {0}}});
        nlohmann::json doc = nlohmann::json::parse(b.gltf());
        for (int edits = 1 + int(rng.next() % 3); edits > 0; --edits) {
            const auto& f = fields[rng.next() % std::size(fields)];
            auto& array = doc[f[0]];
            array[rng.next() % array.size()][f[1]] = values[rng.next() % std::size(values)];
        }
        if (rng.next() % 4 == 0) doc["meshes"][0]["primitives"][0]["mode"] = int(rng.next() % 9) - 1;
        if (rng.next() % 4 == 0) doc["scenes"][0]["nodes"] = {int(rng.next() % 4) - 1, 1};
        fs::path p = dir / "m.gltf";
        test::write_file(p, doc.dump());
        Result<Model> m = load_model(p);
        if (!m) {
            EXPECT_EQ(m.error().kind, ErrorKind::input);
            EXPECT_TRUE(Contains(m.error().message, p.string() + ": "));
        }
    }
    std::string glb = [] {
        test::GltfBuilder b;
        b.triangle();
        return b.glb();
    }();
    for (int round = 0; round < 300; ++round) {
        std::string bytes = glb;
        for (int edits = 1 + int(rng.next() % 4); edits > 0; --edits) {
            bytes[rng.next() % bytes.size()] = char(rng.next());
        }
        if (rng.next() % 8 == 0) bytes.resize(rng.next() % bytes.size());
        fs::path p = dir / "m.glb";
        test::write_file(p, bytes);
        Result<Model> m = load_model(p);
        if (!m) {
            EXPECT_TRUE(Contains(m.error().message, p.string()));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// OBJ

fs::path obj(const std::string& name) { return fs::path(test::source_path("tests/data/obj")) / name; }

TEST(ModelLoading, ObjQuadStaysOneQuad) {
    Model m = load_ok(obj("quad.obj"));
    ASSERT_EQ(m.objects.size(), 1u);
    const Mesh& mesh = mesh_of(m.objects[0]);
    ASSERT_EQ(mesh.face_count(), 1u);
    EXPECT_EQ(mesh.face_size(0), 4u);
    EXPECT_TRUE(mesh.normals.empty());
    EXPECT_EQ(m.objects[0].normals, NormalMode::face);              // no normals, no `s 1`: flat
    expect_vec3(m.materials[m.objects[0].material].kd, dvec3(0.8)); // no material: glint's default
}

TEST(ModelLoading, ObjCubeKeepsQuadsSplitsNormalsAndMapsMtl) {
    Model m = load_ok(obj("cube.obj"));
    ASSERT_EQ(m.objects.size(), 2u);
    const Mesh& red = mesh_of(m.objects[0]);
    const Mesh& glow = mesh_of(m.objects[1]);
    EXPECT_EQ(red.face_count(), 5u);
    EXPECT_EQ(glow.face_count(), 1u);
    for (size_t f = 0; f < red.face_count(); ++f) EXPECT_EQ(red.face_size(f), 4u);
    EXPECT_EQ(red.positions.size(), 20u); // each face its own corners: a position per normal
    ASSERT_EQ(red.normals.size(), red.positions.size());
    for (size_t f = 0; f < red.face_count(); ++f) {
        for (uint32_t k = red.face_offsets[f]; k < red.face_offsets[f + 1]; ++k) {
            expect_vec3(red.normals[red.face_indices[k]], face_normal(red, f));
        }
    }
    const Material& r = m.materials[m.objects[0].material];
    EXPECT_EQ(r.name, "red");
    expect_vec3(r.ka, dvec3(0.1, 0, 0), 1e-6);
    expect_vec3(r.kd, dvec3(0.8, 0.1, 0.1), 1e-6);
    expect_vec3(r.ks, dvec3(0.5), 1e-6);
    EXPECT_NEAR(r.shininess, 40, 1e-6);
    const Material& g = m.materials[m.objects[1].material];
    expect_vec3(g.ke, dvec3(0.2, 0.2, 0), 1e-6);
    expect_vec3(m.bounds_min, dvec3(-0.5));
    expect_vec3(m.bounds_max, dvec3(0.5));
}

TEST(ModelLoading, ObjRejectsMissingIndicesAndForeignMaterialLibraries) {
    fs::path dir = scratch("obj-bad");
    test::write_file(dir / "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
    EXPECT_TRUE(Contains(error_of(dir / "a.obj"), "face 1: vertex index 9 does not exist; the file has 3 vertices"));
    test::write_file(dir / "b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n");
    EXPECT_TRUE(Contains(error_of(dir / "b.obj"), "normal index 2 does not exist; the file has 1 normals"));
    test::write_file(dir / "c.obj", "mtllib ../../secret.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_TRUE(Contains(error_of(dir / "c.obj"), "c.obj: mtllib \"../../secret.mtl\": leaves the model's folder"));
    test::write_file(dir / "d.obj", "mtllib /etc/passwd\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_TRUE(Contains(error_of(dir / "d.obj"), "is an absolute path"));
}

TEST(ModelLoading, ObjMissingMaterialLibraryIsAWarning) {
    fs::path dir = scratch("obj-nomtl");
    test::write_file(dir / "a.obj", "mtllib none.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    Model m = load_ok(dir / "a.obj");
    EXPECT_EQ(m.objects.size(), 1u);
    EXPECT_FALSE(m.warnings.empty());
}

// ---------------------------------------------------------------------------------------------
// Scenes around models

TEST(ModelLoading, SceneFileExpandsAModelItPlaces) {
    fs::path dir = scratch("scene");
    fs::copy_file(sample("SimpleMeshes"), dir / "SimpleMeshes.gltf");
    test::write_file(dir / "s.json", R"({"objects": [{"mesh": "SimpleMeshes.gltf", "translate": [0, 0, -2]}],
                                         "lights": [{"type": "point", "position": [0, 3, 3]}]})");
    Result<Scene> s = load_scene(dir / "s.json");
    ASSERT_TRUE(s.ok()) << s.error().message;
    ASSERT_EQ(s->objects.size(), 2u);
    expect_vec3(dvec3(s->objects[1].transform[3]), dvec3(1, 0, -2));
    EXPECT_EQ(s->lights.size(), 1u);
}

TEST(ModelLoading, SceneFileTakesTheModelsLightsPlacedByItsTransform) {
    fs::path dir = scratch("scene-lights");
    fs::copy_file(sample("LightsSpot"), dir / "LightsSpot.gltf");
    fs::copy_file(fs::path(sample("LightsSpot")).replace_extension(".bin"), dir / "LightsSpot.bin");
    test::write_file(dir / "s.json", R"({"objects": [{"mesh": "LightsSpot.gltf", "translate": [0, 1, 0]}]})");
    Result<Scene> s = load_scene(dir / "s.json");
    ASSERT_TRUE(s.ok()) << s.error().message;
    ASSERT_EQ(s->lights.size(), 3u);
    expect_vec3(s->lights[0].position, dvec3(2, 6, 0));
    expect_vec3(s->lights[0].direction, dvec3(0, -1, 0));
}

TEST(ModelLoading, ModelWithKhrLightsGetsTheViewersToneMapAndTheRigNone) {
    for (const char* name : {"LightsPoint", "LightsSpot"}) {
        Result<Scene> s = scene_from_model(load_ok(sample(name)), sample(name));
        ASSERT_TRUE(s.ok()) << name;
        EXPECT_EQ(s->render.tone_map, ToneMap::khr_pbr_neutral) << name;
        EXPECT_EQ(s->render.exposure, 0.0) << name;
        EXPECT_TRUE(s->render.srgb) << name; // display-encoded, as the viewer shows it
    }
    Result<Scene> rig = scene_from_model(load_ok(sample("Box")), sample("Box"));
    ASSERT_TRUE(rig.ok());
    EXPECT_EQ(rig->render.tone_map, ToneMap::none);
    EXPECT_EQ(rig->render.exposure, 0.0);
    EXPECT_FALSE(rig->render.srgb);
}

TEST(ModelLoading, SceneFileWithAModelsKhrLightsKeepsItsOwnOutputTransform) {
    fs::path dir = scratch("scene-tone");
    fs::copy_file(sample("LightsPoint"), dir / "LightsPoint.gltf");
    fs::copy_file(fs::path(sample("LightsPoint")).replace_extension(".bin"), dir / "LightsPoint.bin");
    test::write_file(dir / "s.json", R"({"objects": [{"mesh": "LightsPoint.gltf"}]})");
    Result<Scene> s = load_scene(dir / "s.json");
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_EQ(s->lights.size(), 3u);
    EXPECT_EQ(s->render.tone_map, ToneMap::none); // a glint scene says what it wants
}

TEST(ModelLoading, DefaultSceneFramesTheModelAndAddsALightRig) {
    Model m = load_ok(sample("Box"));
    Result<Scene> s = scene_from_model(m, sample("Box"));
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->lights.size(), 3u);
    EXPECT_EQ(s->render.width, 512);
    EXPECT_EQ(s->render.shading, Shading::phong);
    EXPECT_EQ(s->camera.fov_y_deg, 40);
    // The bounding sphere lies between near and far, in front of the eye.
    double d = glm::length(s->camera.eye - s->camera.target);
    double r = 0.5 * glm::length(m.bounds_max - m.bounds_min);
    EXPECT_LT(s->camera.near_plane, d - r);
    EXPECT_GT(s->camera.far_plane, d + r);
    EXPECT_GT(s->camera.eye.y, 0);
    EXPECT_GT(s->camera.eye.z, 0);
}

// The scene file's side of the default rig: a placed model and no "lights" key gets the model
// file's rig in the scene camera's frame; an explicit empty list or a scene of shapes does not.
TEST(ModelLoading, SceneThatPlacesAModelAndHasNoLightsGetsTheDefaultRig) {
    fs::path dir = scratch("scene-rig");
    fs::copy_file(sample("SimpleMeshes"), dir / "SimpleMeshes.gltf");
    test::write_file(dir / "rig.json", R"({"camera": {"eye": [3, 1, 4]}, "objects": [{"mesh": "SimpleMeshes.gltf"}]})");
    test::write_file(dir / "dark.json", R"({"objects": [{"mesh": "SimpleMeshes.gltf"}], "lights": []})");
    test::write_file(dir / "ambient.json", R"({"objects": [{"mesh": "SimpleMeshes.gltf"}], "ambient": 0.3})");
    test::write_file(dir / "shapes.json", R"({"objects": [{"shape": {"type": "sphere"}}]})");

    Result<Scene> rig = load_scene(dir / "rig.json");
    ASSERT_TRUE(rig.ok()) << rig.error().message;
    std::vector<Light> expected = default_light_rig(rig->camera);
    ASSERT_EQ(rig->lights.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(rig->lights[i].type, LightType::directional);
        expect_vec3(rig->lights[i].direction, expected[i].direction, 0);
        expect_vec3(rig->lights[i].diffuse, expected[i].diffuse, 0);
    }
    // The key light comes from the camera's side of the model (the rig is in its frame).
    EXPECT_LT(glm::dot(rig->lights[0].direction, glm::normalize(rig->camera.eye - rig->camera.target)), 0);
    expect_vec3(rig->global_ambient, dvec3(default_rig_ambient), 0);

    Result<Scene> dark = load_scene(dir / "dark.json");
    ASSERT_TRUE(dark.ok()) << dark.error().message;
    EXPECT_TRUE(dark->lights.empty());
    Result<Scene> ambient = load_scene(dir / "ambient.json");
    ASSERT_TRUE(ambient.ok()) << ambient.error().message;
    EXPECT_EQ(ambient->lights.size(), 3u);
    expect_vec3(ambient->global_ambient, dvec3(0.3), 0);
    Result<Scene> shapes = load_scene(dir / "shapes.json");
    ASSERT_TRUE(shapes.ok()) << shapes.error().message;
    EXPECT_TRUE(shapes->lights.empty());
}

// Every corner of the box lies inside the image (NDC in [-1, 1], depth in [0, 1]).
void expect_framed(const Scene& s, dvec3 lo, dvec3 hi) {
    dmat4 vp = projection_matrix(s.camera, double(s.render.width) / s.render.height) * view_matrix(s.camera);
    for (int k = 0; k < 8; ++k) {
        dvec3 p((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
        glm::dvec4 c = vp * glm::dvec4(p, 1.0);
        for (int a = 0; a < 2; ++a) EXPECT_LE(std::abs(c[a] / c.w), 1.0) << "corner " << k << " axis " << a;
        EXPECT_GE(c.z / c.w, 0.0);
        EXPECT_LE(c.z / c.w, 1.0);
    }
}

TEST(ModelLoading, CameraAutoFramesEveryObjectOfTheScene) {
    // Two spheres far apart: the default camera (eye [0, 0, 5]) sees neither whole.
    const std::string objects = R"("objects": [{"shape": {"type": "sphere"}, "translate": [-6, 0, 0]},
                                               {"shape": {"type": "sphere"}, "translate": [6, 2, -3]}])";
    Result<Scene> s = parse_scene("{\"camera\": \"auto\", " + objects + "}", "a.json", ".");
    ASSERT_TRUE(s.ok()) << s.error().message;
    expect_vec3(s->camera.target, dvec3(0, 1, -1.5), 1e-3); // the box's centre (of the tessellated spheres)
    expect_vec3(glm::normalize(s->camera.eye - s->camera.target), glm::normalize(dvec3(1, 0.8, 2)), 1e-12);
    expect_framed(*s, dvec3(-7, -1, -4), dvec3(7, 3, 1));

    // --camera auto keeps the file's view direction (here straight from the front) and projection.
    LoadOptions o;
    o.camera.pick = CameraRequest::Pick::automatic;
    Result<Scene> f =
        parse_scene("{\"camera\": {\"projection\": \"orthographic\"}, " + objects + "}", "a.json", ".", o);
    ASSERT_TRUE(f.ok()) << f.error().message;
    EXPECT_EQ(f->camera.projection, Projection::orthographic);
    expect_vec3(glm::normalize(f->camera.eye - f->camera.target), dvec3(0, 0, 1), 1e-12);
    expect_framed(*f, dvec3(-7, -1, -4), dvec3(7, 3, 1));

    // --eye and --target set the direction that auto keeps.
    o.camera.eye = dvec3(0, 10, 0.01);
    o.camera.target = dvec3(0, 0, 0);
    Result<Scene> t = parse_scene("{" + objects + "}", "a.json", ".", o);
    ASSERT_TRUE(t.ok()) << t.error().message;
    expect_vec3(glm::normalize(t->camera.eye - t->camera.target), glm::normalize(dvec3(0, 10, 0.01)), 1e-12);
    expect_framed(*t, dvec3(-7, -1, -4), dvec3(7, 3, 1));
}

TEST(ModelLoading, CameraFlagsOverrideTheFileAndNameThemselvesWhenTheyClash) {
    LoadOptions o;
    o.camera.eye = dvec3(1, 2, 3);
    o.camera.fov_y_deg = 30;
    Result<Scene> s = parse_scene(
        R"({"camera": {"projection": "orthographic"}, "objects": [{"shape": {"type": "sphere"}}]})", "a.json", ".", o);
    ASSERT_TRUE(s.ok()) << s.error().message;
    expect_vec3(s->camera.eye, dvec3(1, 2, 3), 0);
    EXPECT_EQ(s->camera.fov_y_deg, 30);
    EXPECT_EQ(s->camera.projection, Projection::perspective); // --fov makes it perspective

    LoadOptions clash;
    clash.camera.target = dvec3(0, 0, 5); // the default eye
    Result<Scene> c = parse_scene(R"({"objects": [{"shape": {"type": "sphere"}}]})", "a.json", ".", clash);
    ASSERT_FALSE(c.ok());
    EXPECT_TRUE(Contains(c.error().message, "--target: the camera's eye and target must differ")) << c.error().message;
    LoadOptions up;
    up.camera.up = dvec3(0, 0, -2);
    c = parse_scene(R"({"objects": [{"shape": {"type": "sphere"}}]})", "a.json", ".", up);
    ASSERT_FALSE(c.ok());
    EXPECT_TRUE(Contains(c.error().message, "--up: up (0,0,-2) must not be parallel")) << c.error().message;
}

// --camera INDEX|NAME: that camera of the first model a scene places, over the scene's own camera.
TEST(ModelLoading, CameraFlagPicksACameraOfTheFirstPlacedModel) {
    test::GltfBuilder b;
    b.triangle();
    b.doc["cameras"] = {{{"type", "perspective"}, {"name", "front"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}},
                        {{"type", "orthographic"},
                         {"name", "top"},
                         {"orthographic", {{"xmag", 2}, {"ymag", 2}, {"znear", 0}, {"zfar", 20}}}}};
    b.doc["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 5}}});
    b.doc["nodes"].push_back(
        {{"camera", 1}, {"translation", {0, 5, 0}}, {"rotation", {-std::sqrt(0.5), 0, 0, std::sqrt(0.5)}}});
    b.doc["scenes"][0]["nodes"] = {0, 1, 2};
    fs::path dir = scratch("scene-camera-flag");
    test::write_file(dir / "m.gltf", b.gltf());
    test::write_file(dir / "s.json", R"({"camera": {"eye": [9, 9, 9]},
                                         "objects": [{"mesh": "m.gltf", "translate": [1, 0, 0], "scale": 2}]})");
    LoadOptions o;
    o.camera.pick = CameraRequest::Pick::name;
    o.camera.name = "top";
    Result<Scene> s = load_scene(dir / "s.json", o);
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_EQ(s->camera.projection, Projection::orthographic);
    expect_vec3(s->camera.eye, dvec3(1, 10, 0), 1e-12); // placed by the object's transform
    EXPECT_NEAR(s->camera.ymag, 4, 1e-12);              // and scaled with it
    EXPECT_EQ(s->lights.size(), 3u);                    // the rig, in that camera's frame
    expect_vec3(s->lights[0].direction, default_light_rig(s->camera)[0].direction, 0);

    o.camera.pick = CameraRequest::Pick::index;
    o.camera.index = 7;
    Result<Scene> missing = load_scene(dir / "s.json", o);
    ASSERT_FALSE(missing.ok());
    EXPECT_TRUE(Contains(missing.error().message, "cameras: camera 7 was asked for; the file has 2"))
        << missing.error().message;
    test::write_file(dir / "shapes.json", R"({"objects": [{"shape": {"type": "sphere"}}]})");
    Result<Scene> none = load_scene(dir / "shapes.json", o);
    ASSERT_FALSE(none.ok());
    EXPECT_TRUE(Contains(none.error().message, "--camera 7: the scene places no model file")) << none.error().message;

    // A model file rendered directly: the same pick, and auto ignores the file's camera.
    Result<Scene> direct = load_scene_file(dir / "m.gltf", o);
    ASSERT_FALSE(direct.ok());
    o.camera.index = 1;
    direct = load_scene_file(dir / "m.gltf", o);
    ASSERT_TRUE(direct.ok()) << direct.error().message;
    EXPECT_EQ(direct->camera.projection, Projection::orthographic);
    o.camera.pick = CameraRequest::Pick::automatic;
    direct = load_scene_file(dir / "m.gltf", o);
    ASSERT_TRUE(direct.ok()) << direct.error().message;
    EXPECT_EQ(direct->camera.projection, Projection::perspective);
    expect_vec3(glm::normalize(direct->camera.eye - direct->camera.target), glm::normalize(dvec3(1, 0.8, 2)), 1e-12);
}

} // namespace
} // namespace glint
