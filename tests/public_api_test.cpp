// The public API (<glint/...> only, as an embedder sees it): loading by file type, validation of
// scenes built in code, struct defaults against a scene file's, writing images by extension.
// tests/embed/ builds a separate project against the same headers.
#include <glint/image_io.h>
#include <glint/scene_file.h>
#include <glint/scene_validation.h>

#include "test_util.h"

#include <gtest/gtest.h>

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

TEST(PublicApi, EveryLectureSceneAndTheShowcasePassValidation) {
    std::vector<fs::path> files{test::source_path("scenes/showcase.json"), test::source_path("scenes/many_lights.json")};
    for (const auto& e : fs::directory_iterator(test::source_path("scenes/lecture")))
        if (e.path().extension() == ".json") files.push_back(e.path());
    ASSERT_GT(files.size(), 10u);
    for (const fs::path& f : files) {
        auto scene = load_scene_file(f);
        ASSERT_TRUE(scene.ok()) << scene.error().message;
        Status s = validate_scene(*scene);
        EXPECT_TRUE(s.ok()) << f << ": " << (s.ok() ? "" : s.error().message);
    }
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
}

// What a scene file gets for what it leaves out is what the structs hold.
TEST(PublicApi, StructDefaultsAreTheSceneFileDefaults) {
    auto dir = test::fresh_test_dir("public_api.");
    const fs::path file = dir / "defaults.json";
    std::ofstream(file) << R"({"materials": {"m": {}}, "objects": [{"shape": {"type": "sphere"}, "material": "m"}],
                              "lights": [{"type": "area"}]})";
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
            if (i % 4 != 3) EXPECT_NEAR(back->rgba[i], image.rgba[i] / 255.0f, 1e-6f) << name << " " << i;
    }
    Status bad = write_image(dir / "a.bmp", image);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("a.bmp"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "a.bmp"));
}
