// The public API (<glint/...> only, as an embedder sees it): loading by file type, validation of
// scenes built in code, struct defaults against a scene file's, writing images by extension.
// tests/embed/ builds a separate project against the same headers.
#include <glint/image_io.h>
#include <glint/scene_file.h>
#include <glint/scene_validation.h>

#include "test_util.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace glint;

TEST(PublicApi, LoadSceneFileRefusesAnUnknownFileTypeByName) {
    auto dir = test::fresh_test_dir("public_api.");
    const fs::path stl = dir / "part.stl";
    std::ofstream(stl) << "solid part\nendsolid part\n";
    auto scene = load_scene_file(stl);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().message, stl.string() + ": unknown file type .stl (expected .json, .gltf, .glb, .obj)");
    EXPECT_EQ(scene.error().domain, ErrorDomain::input_file);
}

namespace {
bool is_scene_file(const fs::path& p) {
    const std::string e = p.extension().string();
    return e == ".json" || e == ".gltf" || e == ".glb" || e == ".obj";
}
} // namespace

// validate_scene (which Renderer::prepare calls) must accept everything the loaders accept, or a
// file the CLI loads would then be refused at render time: every scene and model in scenes/ and
// tests/data (glTF punctual lights included) loads and validates, and every hostile file either is
// refused by its loader or validates too.
// The camera flags' request, through the public options: an override lands as given, framing
// keeps the view direction, and an impossible camera is an input error.
TEST(PublicApi, LoadSceneFileTakesACameraRequest) {
    const fs::path box = test::source_path("tests/data/gltf/BoxTextured/BoxTextured.gltf");
    SceneFileOptions o;
    o.camera.eye = dvec3(3, 2, 4);
    o.camera.target = dvec3(0, 0, 0);
    auto placed = load_scene_file(box, o);
    ASSERT_TRUE(placed.ok()) << placed.error().message;
    EXPECT_EQ(placed->camera.eye, dvec3(3, 2, 4));
    EXPECT_EQ(placed->camera.target, dvec3(0, 0, 0));

    SceneFileOptions framed = o;
    framed.camera.pick = CameraRequest::Pick::automatic;
    auto whole = load_scene_file(box, framed);
    ASSERT_TRUE(whole.ok()) << whole.error().message;
    const dvec3 asked = glm::normalize(dvec3(0, 0, 0) - dvec3(3, 2, 4));
    const dvec3 got = glm::normalize(whole->camera.target - whole->camera.eye);
    EXPECT_GT(glm::dot(asked, got), 1 - 1e-9) << "framing keeps the view direction";

    SceneFileOptions bad;
    bad.camera.eye = bad.camera.target = dvec3(1, 1, 1);
    auto refused = load_scene_file(box, bad);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().kind, ErrorKind::input);
    EXPECT_NE(refused.error().message.find("must differ"), std::string::npos) << refused.error().message;
}

TEST(PublicApi, EverySceneTheLoadersAcceptPassesValidation) {
    size_t checked = 0;
    for (const char* dir : {"scenes", "tests/data/gltf", "tests/data/obj"})
        for (const auto& e : fs::recursive_directory_iterator(test::source_path(dir))) {
            // Gallery files (gallery.json, shadows_gallery.json) list scenes; they are not scenes.
            if (!e.is_regular_file() || !is_scene_file(e.path()) ||
                e.path().filename().string().ends_with("gallery.json"))
                continue;
            auto scene = load_scene_file(e.path());
            ASSERT_TRUE(scene.ok()) << scene.error().message;
            Status s = validate_scene(*scene);
            EXPECT_TRUE(s.ok()) << e.path() << ": " << (s.ok() ? "" : s.error().message);
            ++checked;
        }
    EXPECT_GT(checked, 30u);
    size_t hostile_loaded = 0;
    for (const auto& e : fs::recursive_directory_iterator(test::source_path("tests/data/hostile"))) {
        if (!e.is_regular_file() || !is_scene_file(e.path()) || e.path().parent_path().filename() == "gallery")
            continue;
        auto scene = load_scene_file(e.path());
        if (!scene.ok()) continue;
        ++hostile_loaded;
        Status s = validate_scene(*scene);
        EXPECT_TRUE(s.ok()) << e.path() << ": " << (s.ok() ? "" : s.error().message);
    }
    std::printf("%zu scenes and models validated, and %zu hostile files that load\n", checked, hostile_loaded);
}

TEST(PublicApi, ValidateSceneRefusesWhatAFileCouldNotSay) {
    Scene scene;
    scene.objects.push_back({"ball", SphereShape{}, dmat4(1.0), 7});
    Status s = validate_scene(scene);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().domain, ErrorDomain::scene);
    EXPECT_EQ(s.error().message, "objects[0].material: 7 is out of range (the scene has 1 material)");

    scene.objects[0].material = 0; // no materials: the default one
    EXPECT_TRUE(validate_scene(scene).ok());
    scene.camera.target = scene.camera.eye;
    EXPECT_FALSE(validate_scene(scene).ok());
    scene.camera = Camera{};
    // An orthographic camera in code: its size is checked, its fov is not (it has none), and
    // near may be 0.
    scene.camera.projection = Projection::orthographic;
    scene.camera.fov_y_deg = 0;
    scene.camera.near_plane = 0;
    EXPECT_TRUE(validate_scene(scene).ok());
    scene.camera.ymag = 0;
    s = validate_scene(scene);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message, "camera.ymag: must be finite and > 0, got 0");
    scene.camera.ymag = 1;
    scene.camera.xmag = -1;
    EXPECT_FALSE(validate_scene(scene).ok());
    scene.camera.projection = Projection::perspective;
    scene.camera.xmag = 0;
    s = validate_scene(scene);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message, "camera.fov_y_deg: must be in (0, 180), got 0");
    scene.camera = Camera{};
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh->add_face({0, 1, 3});
    scene.objects[0].shape = MeshShape{mesh, "code"};
    s = validate_scene(scene);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("objects[0].shape.face_indices[2]: 3 is out of range"), std::string::npos)
        << s.error().message;
    Light spot;
    spot.type = LightType::spot;
    spot.cutoff_deg = 95;
    scene.objects.clear();
    scene.lights = {spot};
    s = validate_scene(scene);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("lights[0].cutoff_deg"), std::string::npos) << s.error().message;
    // A directional light ignores attenuation (glTF's keep the struct's value, code may zero it).
    Light sun;
    sun.type = LightType::directional;
    sun.attenuation = dvec3(0);
    scene.lights = {sun};
    EXPECT_TRUE(validate_scene(scene).ok());
    scene.lights[0].type = LightType::point;
    s = validate_scene(scene);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().message, "lights[0].attenuation: must be >= 0 and not all 0, got [0, 0, 0]");
}

// What a scene file gets for what it leaves out is what the structs hold.
TEST(PublicApi, StructDefaultsAreTheSceneFileDefaults) {
    auto dir = test::fresh_test_dir("public_api.");
    const fs::path file = dir / "defaults.json";
    std::ofstream(file) << R"({"materials": {"m": {}}, "objects": [{"shape": {"type": "sphere"}, "material": "m"}],
                              "lights": [{"type": "area", "center": [0, 2, 0], "u": [1, 0, 0], "v": [0, 0, 1]}]})";
    auto loaded = load_scene_file(file);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const Scene code;
    const Material m;
    const Light l;
    EXPECT_EQ(loaded->global_ambient, code.global_ambient);
    ASSERT_EQ(loaded->materials.size(), 1u);
    EXPECT_EQ(loaded->materials[0].ka, m.ka);
    EXPECT_EQ(loaded->materials[0].kd, m.kd);
    EXPECT_EQ(loaded->materials[0].ks, m.ks);
    EXPECT_EQ(loaded->materials[0].shininess, m.shininess);
    EXPECT_EQ(default_material().kd, m.kd);
    ASSERT_EQ(loaded->lights.size(), 1u);
    EXPECT_EQ(loaded->lights[0].samples_u * loaded->lights[0].samples_v, l.samples_u * l.samples_v);
    EXPECT_EQ(loaded->render.viewer, code.render.viewer);
    EXPECT_EQ(loaded->render.specular, code.render.specular);
    EXPECT_EQ(loaded->camera.fov_y_deg, code.camera.fov_y_deg);
}

TEST(PublicApi, WriteImagePicksTheFormatByExtensionAndRefusesOthers) {
    auto dir = test::fresh_test_dir("public_api.");
    Image8 image(3, 2);
    for (size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = uint8_t(i * 10);
    for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    ASSERT_TRUE(write_image(dir / "a.PNG", image).ok());
    ASSERT_TRUE(write_image(dir / "a.pfm", image).ok());
    for (const char* name : {"a.PNG", "a.pfm"}) {
        auto back = read_image(dir / name);
        ASSERT_TRUE(back.ok()) << back.error().message;
        ASSERT_EQ(back->width, 3);
        for (size_t i = 0; i < image.rgba.size(); ++i)
            if (i % 4 != 3) {
                EXPECT_NEAR(back->rgba[i], image.rgba[i] / 255.0f, 1e-6f) << name << " " << i;
            }
    }
    Status bad = write_image(dir / "a.bmp", image);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("a.bmp"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "a.bmp"));
}
