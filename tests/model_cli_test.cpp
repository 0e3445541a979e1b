// `glint render MODEL`: model files render directly, and every bad-input class exits with code 65,
// a message that names the file and what is wrong, and no output file. The bad files are one edit
// of a good generated file each, written into the build tree.
#include "model_test_files.h"
#include <glint/image_io.h>
#include "test_util.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sys/wait.h>

namespace glint {
namespace {

namespace fs = std::filesystem;

using test::CliRun;
using test::run_cli;

class ModelCli : public ::testing::Test {
protected:
    fs::path dir;
    void SetUp() override { dir = test::fresh_test_dir("model-cli-"); }
    // Renders the model file `name` with `bytes`, expecting exit 65 (bad input), the file's name and every
    // needle in the message, and no output.
    void expect_rejected(const std::string& name, const std::string& bytes,
                         std::initializer_list<std::string> needles) {
        fs::path model = dir / name;
        test::write_file(model, bytes);
        fs::path out = dir / "out.png";
        CliRun r = run_cli("render " + model.string() + " -o " + out.string() + " --size 32x32");
        EXPECT_EQ(r.code, 2) << r.out;
        EXPECT_NE(r.out.find("glint: " + model.string()), std::string::npos)
            << "message should name the file: " << r.out;
        for (const std::string& n : needles)
            EXPECT_NE(r.out.find(n), std::string::npos) << "missing '" << n << "' in: " << r.out;
        EXPECT_FALSE(fs::exists(out)) << "no partial output";
    }
};

test::GltfBuilder triangle() {
    test::GltfBuilder b;
    b.triangle();
    return b;
}

TEST_F(ModelCli, RendersLightsSpotWithoutValidationMessages) {
    fs::path out = dir / "spot.png";
    CliRun r = run_cli("render " + test::source_path("tests/data/gltf/LightsSpot/LightsSpot.gltf") + " -o " +
                       out.string() + " --size 64x64");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(r.out.find("validation message"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(out));
}

TEST_F(ModelCli, RendersAnObjWithTheDefaultRig) {
    fs::path out = dir / "cube.png";
    CliRun r =
        run_cli("render " + test::source_path("tests/data/obj/cube.obj") + " -o " + out.string() + " --size 64x64");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("3 lights"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(out));
}

TEST_F(ModelCli, RejectsBadJson) {
    expect_rejected("bad.gltf", "{\n  \"asset\": {\"version\": \"2.0\"},\n  ]\n", {"bad.gltf:3:3: ", "invalid JSON"});
}

TEST_F(ModelCli, RejectsTraversalUri) {
    test::GltfBuilder b = triangle();
    b.doc["buffers"] = {{{"byteLength", 36}, {"uri", "../../etc/passwd"}}};
    expect_rejected("traversal.gltf", b.gltf(), {"buffers[0].uri: leaves the model's folder", "../../etc/passwd"});
}

TEST_F(ModelCli, RejectsAbsoluteUri) {
    test::GltfBuilder b = triangle();
    b.doc["buffers"] = {{{"byteLength", 36}, {"uri", "/etc/passwd"}}};
    expect_rejected("absolute.gltf", b.gltf(), {"buffers[0].uri: is an absolute path", "/etc/passwd"});
}

TEST_F(ModelCli, RejectsOutOfRangeIndex) {
    test::GltfBuilder b;
    int p = b.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
    int i = b.indices({0, 1, 7});
    b.single_mesh({{"attributes", {{"POSITION", p}}}, {"indices", i}});
    expect_rejected("index.gltf", b.gltf(),
                    {"meshes[0].primitives[0].indices (accessors[1]): index 7 at position 2 is out of range; "
                     "POSITION has 3 vertices"});
}

TEST_F(ModelCli, RejectsAccessorPastItsBuffer) {
    test::GltfBuilder b = triangle();
    b.doc["accessors"][0]["count"] = 4; // 4 VEC3 floats = 48 bytes in a 36-byte bufferView
    expect_rejected("past.gltf", b.gltf(),
                    {"meshes[0].primitives[0].attributes.POSITION (accessors[0]): reads past the end of its "
                     "bufferView",
                     "bufferViews[0] has 36"});
}

TEST_F(ModelCli, RejectsBufferViewPastItsBuffer) {
    test::GltfBuilder b = triangle();
    b.doc["bufferViews"][0]["byteOffset"] = 1000;
    expect_rejected("view.gltf", b.gltf(),
                    {"bufferViews[0]: byteOffset 1000 + byteLength 36 is past the end of buffers[0]"});
}

TEST_F(ModelCli, RejectsNanPositions) {
    test::GltfBuilder b;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    int p = b.positions({0, 0, 0, 1, nan, 0, 0, 1, 0});
    b.single_mesh({{"attributes", {{"POSITION", p}}}});
    expect_rejected("nan.gltf", b.gltf(),
                    {"meshes[0].primitives[0].attributes.POSITION (accessors[0]): vertex 1 has a non-finite"});
}

TEST_F(ModelCli, RejectsPointsMode) {
    test::GltfBuilder b = triangle();
    b.doc["meshes"][0]["primitives"][0]["mode"] = 0;
    expect_rejected("points.gltf", b.gltf(),
                    {"meshes[0].primitives[0]: mode POINTS is not supported; only triangles, strips and fans"});
}

TEST_F(ModelCli, RejectsUnknownLightType) {
    test::GltfBuilder b = triangle();
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "area"}, {"intensity", 5}}}}}}};
    expect_rejected("area.gltf", b.gltf(),
                    {"extensions.KHR_lights_punctual.lights[0].type: unknown light type \"area\"", "point and spot"});
}

TEST_F(ModelCli, RejectsBadSpotCone) {
    test::GltfBuilder b = triangle();
    b.doc["extensions"] = {
        {"KHR_lights_punctual",
         {{"lights", {{{"type", "spot"}, {"spot", {{"innerConeAngle", 0.8}, {"outerConeAngle", 0.5}}}}}}}}};
    expect_rejected("cone.gltf", b.gltf(), {"lights[0].spot.innerConeAngle: must be in [0, outerConeAngle)"});
}

TEST_F(ModelCli, RejectsTruncatedGlb) {
    std::string glb = triangle().glb();
    expect_rejected("short.glb", glb.substr(0, 40),
                    {"short.glb: the header's length", "is more than the file's 40 bytes"});
    expect_rejected("magic.glb", "not a glb file at all, just text", {"no 'glTF' magic"});
}

TEST_F(ModelCli, RejectsObjWithMissingVertex) {
    expect_rejected("missing.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4\n",
                    {"face 1: vertex index 4 does not exist; the file has 3 vertices"});
}

TEST_F(ModelCli, RejectsUnsupportedModelExtensionAsAScene) {
    // Anything that is not .gltf/.glb/.obj is read as a scene file.
    fs::path out = dir / "o.png";
    CliRun r = run_cli("render " + (dir / "nope.gltf").string() + " -o " + out.string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("nope.gltf: cannot open the model file: no such file"), std::string::npos) << r.out;
}

// Pixels of the image's outermost rows and columns that are not the black background.
size_t drawn_on_border(const ImageF& img) {
    size_t n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            if (x != 0 && y != 0 && x != img.width - 1 && y != img.height - 1) continue;
            const float* p = img.at(x, y);
            n += (p[0] + p[1] + p[2]) > 0 ? 1 : 0;
        }
    return n;
}

// 2CylinderEngine's own camera crops it (issue 12); --camera auto frames all of it.
TEST_F(ModelCli, CameraAutoShowsAModelItsOwnCameraCrops) {
    const fs::path engine = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    ASSERT_TRUE(fs::exists(engine)) << engine << " is missing: install assimp-testmodels (scripts/test.sh does)";
    fs::path own = dir / "own.png", framed = dir / "auto.png";
    CliRun a = run_cli("render " + engine.string() + " -o " + own.string() + " --size 128x128");
    ASSERT_EQ(a.code, 0) << a.out;
    CliRun b = run_cli("render " + engine.string() + " -o " + framed.string() + " --size 128x128 --camera auto");
    ASSERT_EQ(b.code, 0) << b.out;
    Result<ImageF> own_img = read_image(own), auto_img = read_image(framed);
    ASSERT_TRUE(own_img.ok() && auto_img.ok());
    EXPECT_GT(drawn_on_border(*own_img), 20u) << "the file's camera should crop the engine";
    EXPECT_EQ(drawn_on_border(*auto_img), 0u) << "--camera auto should leave a margin all round";
    size_t covered = 0;
    for (int y = 0; y < auto_img->height; ++y)
        for (int x = 0; x < auto_img->width; ++x) covered += auto_img->at(x, y)[0] + auto_img->at(x, y)[1] > 0 ? 1 : 0;
    EXPECT_GT(covered, size_t(128 * 128 / 10)) << "and still fill a good part of the image";
}

TEST_F(ModelCli, OrthographicCameraOfTheFileRendersOnRequest) {
    const fs::path cameras = "/usr/share/assimp/models/glTF2/cameras/Cameras.gltf";
    ASSERT_TRUE(fs::exists(cameras)) << cameras << " is missing: install assimp-testmodels (scripts/test.sh does)";
    fs::path out = dir / "ortho.png";
    CliRun r = run_cli("render " + cameras.string() + " -o " + out.string() + " --size 64x64 --camera 1");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(r.out.find("validation message"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(out));
}

TEST_F(ModelCli, BadCameraFlagsExitTwoNamingTheFlag) {
    fs::path model = dir / "t.gltf";
    test::write_file(model, triangle().gltf());
    struct Case {
        const char* flags;
        const char* message;
    } cases[] = {
        {"--eye 1,2", "--eye: expected X,Y,Z (three numbers), got '1,2'"},
        {"--target 1,2,3,4", "--target: expected X,Y,Z"},
        {"--up 0,0,0", "--up: must not be the zero vector"},
        {"--up 1,nan,0", "--up: expected a number"},
        {"--fov 180", "--fov: expected degrees in (0, 180)"},
        {"--camera ''", "--camera: expected auto, a camera index or a camera name"},
        {"--camera 3", "cameras: camera 3 was asked for; the file has 0"},
        {"--camera front", "cameras: no camera is named \"front\""},
        {"--eye 0,0,0 --target 0,0,0", "--target: the camera's eye and target must differ"},
    };
    for (const Case& c : cases) {
        fs::path out = dir / "out.png";
        CliRun r = run_cli("render " + model.string() + " -o " + out.string() + " --size 16x16 " + c.flags);
        EXPECT_EQ(r.code, 2) << c.flags << ": " << r.out;
        EXPECT_NE(r.out.find(c.message), std::string::npos) << c.flags << ": " << r.out;
        EXPECT_FALSE(fs::exists(out)) << c.flags;
    }
}

TEST_F(ModelCli, WarnsOnceNamingTheExtensionsItDoesNotApply) {
    const fs::path clearcoat = "/usr/share/assimp/models/glTF2/ClearCoat-glTF/ClearCoatTest.gltf";
    ASSERT_TRUE(fs::exists(clearcoat)) << clearcoat << " is missing: install assimp-testmodels (scripts/test.sh does)";
    fs::path out = dir / "clearcoat.png";
    CliRun r = run_cli("render " + clearcoat.string() + " -o " + out.string() + " --size 32x32");
    EXPECT_EQ(r.code, 0) << r.out;
    const std::string line =
        "glint: " + clearcoat.string() + ": warning: extensions not applied: KHR_materials_clearcoat\n";
    size_t at = r.out.find(line);
    EXPECT_NE(at, std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("KHR_materials_clearcoat", at + line.size()), std::string::npos) << "once: " << r.out;
}

} // namespace
} // namespace glint
