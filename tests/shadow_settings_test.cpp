// Shadows as a user sets them (docs/scene-format.md, "Shadows", is the contract): the scene file's
// forms (a light's "shadows", render.shadows as a bool or an object of settings) and their
// messages; the checks a scene built in code gets; the command line's flags (--shadows,
// --no-shadows, --shadow-resolution, --shadow-filter, --shadow-bias, --shadow-slope-bias,
// --area-shadows), their usage errors, and that they reach the render, a glTF model's included.
#include "io/scene_json.h"
#include "model_test_files.h"
#include "test_util.h"

#include <glint/image_io.h>
#include <glint/scene_validation.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace glint {
namespace {

namespace fs = std::filesystem;

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

// A sphere over a floor under two point lights, dim enough that no lit floor pixel clamps;
// `render` (the render section's keys) and `light1` (",\"key\": value" pairs for the second
// light) are spliced in as JSON text, empty for none.
std::string scene_text(const std::string& render, const std::string& light1 = "") {
    return R"({"image": {"width": 48, "height": 48},
  "camera": {"eye": [0, 3, 4], "target": [0, 0, 0]},
  "objects": [{"shape": {"type": "plane", "size": 6}},
              {"shape": {"type": "sphere", "radius": 0.5}, "translate": [0, 1, 0]}],
  "lights": [{"type": "point", "position": [0, 3, 0], "diffuse": 0.5, "specular": 0.2},
             {"type": "point", "position": [2, 3, 0], "diffuse": 0.5, "specular": 0.2)" +
           light1 + "}]" + (render.empty() ? "" : R"(, "render": {)" + render + "}") + "}";
}

Scene parsed(const std::string& text) {
    Result<Scene> scene = parse_scene(text, "t.json", "scenes", {});
    if (!scene.ok()) {
        ADD_FAILURE() << scene.error().message;
        return {};
    }
    return std::move(scene).value();
}

std::string error_of(const std::string& text) {
    Result<Scene> scene = parse_scene(text, "t.json", "scenes", {});
    if (scene.ok()) {
        ADD_FAILURE() << "expected an error for: " << text;
        return "";
    }
    EXPECT_EQ(scene.error().kind, ErrorKind::input);
    return scene.error().message;
}

// The settings docs/scene-format.md gives as the defaults.
void expect_default_settings(const ShadowSettings& s) {
    EXPECT_EQ(s.resolution, 1024);
    EXPECT_EQ(s.bias, 1.0);
    EXPECT_EQ(s.slope_bias, 1.0);
    EXPECT_EQ(s.filter, ShadowFilter::pcf);
    EXPECT_EQ(s.area, AreaShadows::per_sample);
}

TEST(ShadowSettings, AbsentMeansThePureLocalModel) {
    Scene s = parsed(scene_text(""));
    EXPECT_FALSE(s.render.shadows.all);
    EXPECT_FALSE(s.lights[0].shadows);
    EXPECT_FALSE(s.lights[1].shadows);
    EXPECT_FALSE(scene_has_shadows(s));
    expect_default_settings(s.render.shadows);
}

TEST(ShadowSettings, RenderShadowsTrueMakesEveryLightCast) {
    Scene s = parsed(scene_text(R"("shadows": true)"));
    EXPECT_TRUE(s.render.shadows.all);
    EXPECT_TRUE(casts_shadows(s, s.lights[0]));
    EXPECT_TRUE(casts_shadows(s, s.lights[1]));
    expect_default_settings(s.render.shadows);
}

TEST(ShadowSettings, RenderShadowsFalseLeavesItToEachLight) {
    Scene s = parsed(scene_text(R"("shadows": false)", R"(, "shadows": true)"));
    EXPECT_FALSE(s.render.shadows.all);
    EXPECT_FALSE(casts_shadows(s, s.lights[0]));
    EXPECT_TRUE(casts_shadows(s, s.lights[1]));
    Scene alone = parsed(scene_text("", R"(, "shadows": true)"));
    EXPECT_FALSE(casts_shadows(alone, alone.lights[0]));
    EXPECT_TRUE(casts_shadows(alone, alone.lights[1]));
}

TEST(ShadowSettings, AnObjectMeansEveryLightUnlessItSaysAllFalse) {
    Scene s = parsed(scene_text(R"("shadows": {"resolution": 256})"));
    EXPECT_TRUE(s.render.shadows.all);
    EXPECT_EQ(s.render.shadows.resolution, 256);
    EXPECT_EQ(s.render.shadows.filter, ShadowFilter::pcf);
    Scene one = parsed(scene_text(R"("shadows": {"all": false, "filter": "none"})", R"(, "shadows": true)"));
    EXPECT_FALSE(casts_shadows(one, one.lights[0]));
    EXPECT_TRUE(casts_shadows(one, one.lights[1]));
    EXPECT_EQ(one.render.shadows.filter, ShadowFilter::none);
}

TEST(ShadowSettings, EveryKeyOfTheObjectIsRead) {
    Scene s = parsed(scene_text(
        R"("shadows": {"all": true, "resolution": 16, "bias": 2.5, "slope_bias": 0, "filter": "smooth", "area": "shared"})"));
    const ShadowSettings& r = s.render.shadows;
    EXPECT_TRUE(r.all);
    EXPECT_EQ(r.resolution, 16);
    EXPECT_EQ(r.bias, 2.5);
    EXPECT_EQ(r.slope_bias, 0.0);
    EXPECT_EQ(r.filter, ShadowFilter::smooth);
    EXPECT_EQ(r.area, AreaShadows::shared);
    Scene top = parsed(scene_text(R"("shadows": {"resolution": 8192, "bias": 100, "slope_bias": 100})"));
    EXPECT_EQ(top.render.shadows.resolution, 8192);
    EXPECT_EQ(top.render.shadows.bias, 100.0);
    EXPECT_EQ(top.render.shadows.slope_bias, 100.0);
}

// Each wrong type or value names the file, the JSON path and what is allowed.
TEST(ShadowSettings, FileErrorsNameTheFileThePathAndWhatIsAllowed) {
    struct Case {
        std::string render, light1;
        std::vector<std::string> needles;
    };
    const std::vector<Case> cases = {
        {"", R"(, "shadows": "yes")", {"lights[1].shadows", "\"yes\""}},
        {"", R"(, "shadows": 1)", {"lights[1].shadows"}},
        {R"("shadows": "on")", "", {"render.shadows: expected true, false or an object", "\"on\""}},
        {R"("shadows": [true])", "", {"render.shadows: expected true, false or an object"}},
        {R"("shadows": {"blur": 2})", "", {"render.shadows.blur: unknown field"}},
        {R"("shadows": {"resolutoin": 512})", "", {"render.shadows.resolutoin: unknown field", "resolution"}},
        {R"("shadows": {"all": "true"})", "", {"render.shadows.all"}},
        {R"("shadows": {"resolution": 5})", "", {"render.shadows.resolution", "16", "8192", "5"}},
        {R"("shadows": {"resolution": 8193})", "", {"render.shadows.resolution", "8193"}},
        {R"("shadows": {"resolution": 100.5})", "", {"render.shadows.resolution"}},
        {R"("shadows": {"bias": -0.5})", "", {"render.shadows.bias", "100"}},
        {R"("shadows": {"slope_bias": 101})", "", {"render.shadows.slope_bias", "101"}},
        {R"("shadows": {"bias": "1"})", "", {"render.shadows.bias"}},
        {R"("shadows": {"filter": "soft"})", "", {"render.shadows.filter", "none", "pcf", "smooth", "\"soft\""}},
        {R"("shadows": {"area": "per-sample"})", "", {"render.shadows.area", "per_sample", "shared"}},
    };
    for (const Case& c : cases) {
        const std::string m = error_of(scene_text(c.render, c.light1));
        SCOPED_TRACE(c.render + c.light1);
        EXPECT_TRUE(Contains(m, "t.json"));
        for (const std::string& n : c.needles) EXPECT_TRUE(Contains(m, n));
    }
}

// A scene built in code is held to the file's ranges (Renderer::prepare calls validate_scene),
// with the field named as a file would name it.
TEST(ShadowSettings, ValidateSceneChecksCodeBuiltSettings) {
    Scene scene;
    scene.objects.push_back({"ball", SphereShape{}, dmat4(1.0), 0});
    scene.lights.push_back(Light{});
    scene.render.shadows.all = true;
    ASSERT_TRUE(validate_scene(scene).ok());
    struct Case {
        void (*edit)(ShadowSettings&);
        std::string message;
    };
    const std::vector<Case> cases = {
        {[](ShadowSettings& s) { s.resolution = 5; },
         "render.shadows.resolution: must be in [16, 8192] (texels per side), got 5"},
        {[](ShadowSettings& s) { s.resolution = 8193; },
         "render.shadows.resolution: must be in [16, 8192] (texels per side), got 8193"},
        {[](ShadowSettings& s) { s.bias = -1; }, "render.shadows.bias: must be in [0, 100] (texels), got -1"},
        {[](ShadowSettings& s) { s.bias = std::nan(""); },
         "render.shadows.bias: must be in [0, 100] (texels), got nan"},
        {[](ShadowSettings& s) { s.slope_bias = 100.5; },
         "render.shadows.slope_bias: must be in [0, 100] (texels), got 100.5"},
        {[](ShadowSettings& s) { s.filter = ShadowFilter(7); },
         "render.shadows.filter: must be none, pcf or smooth, got 7"},
        {[](ShadowSettings& s) { s.area = AreaShadows(9); },
         "render.shadows.area: must be per_sample or shared, got 9"},
    };
    for (const Case& c : cases) {
        Scene bad = scene;
        c.edit(bad.render.shadows);
        Status s = validate_scene(bad);
        ASSERT_FALSE(s.ok()) << c.message;
        EXPECT_EQ(s.error().domain, ErrorDomain::scene);
        EXPECT_EQ(s.error().message, c.message);
        // The settings are checked whether or not a light casts, as a file's are.
        bad.render.shadows.all = false;
        EXPECT_FALSE(validate_scene(bad).ok()) << c.message;
    }
    Scene edges = scene;
    edges.render.shadows = {true, 16, 0.0, 100.0, ShadowFilter::smooth, AreaShadows::shared};
    EXPECT_TRUE(validate_scene(edges).ok());
}

// ---- the command line -------------------------------------------------------------------------

const char* const kShadowFlags[] = {"--shadows",     "--no-shadows",        "--shadow-resolution", "--shadow-filter",
                                    "--shadow-bias", "--shadow-slope-bias", "--area-shadows"};

// Every command that takes the scene flags lists the shadow flags in its --help.
TEST(ShadowFlags, EveryCommandWithSceneFlagsListsThem) {
    for (const char* command : {"render", "truth", "sweep", "motion"}) {
        const test::CliRun r = test::run_cli(std::string(command) + " --help");
        SCOPED_TRACE(command);
        EXPECT_EQ(r.code, 0) << r.out;
        for (const char* flag : kShadowFlags) EXPECT_TRUE(Contains(r.out, flag));
    }
}

// Bad values are usage errors (exit 2) naming the flag and the allowed range or names, found
// before any device is made or output written.
TEST(ShadowFlags, BadValuesNameTheFlagAndTheRange) {
    const fs::path dir = test::fresh_test_dir("shadow-flags-");
    const fs::path scene = dir / "s.json";
    std::ofstream(scene) << scene_text("");
    const fs::path out = dir / "out.png";
    struct Case {
        std::string flags;
        std::vector<std::string> needles;
    };
    const std::vector<Case> cases = {
        {"--shadow-resolution 5", {"--shadow-resolution", "[16, 8192]", "'5'"}},
        {"--shadow-resolution 8193", {"--shadow-resolution", "[16, 8192]"}},
        {"--shadow-resolution 1024.5", {"--shadow-resolution", "[16, 8192]"}},
        {"--shadow-resolution ''", {"--shadow-resolution", "[16, 8192]"}},
        {"--shadow-bias -1", {"--shadow-bias", "[0, 100]", "'-1'"}},
        {"--shadow-bias nan", {"--shadow-bias", "[0, 100]"}},
        {"--shadow-slope-bias 1e9", {"--shadow-slope-bias", "[0, 100]"}},
        {"--shadow-slope-bias x", {"--shadow-slope-bias", "[0, 100]"}},
        {"--shadow-filter soft", {"--shadow-filter", "none | pcf | smooth", "'soft'"}},
        {"--area-shadows per_sample", {"--area-shadows", "per-sample | shared", "'per_sample'"}},
        {"--shadows --no-shadows", {"--shadows and --no-shadows"}},
        {"--shadows=yes", {"--shadows takes no value"}},
        {"--shadow-resolution", {"--shadow-resolution needs a value"}},
    };
    for (const char* command : {"render", "truth"}) {
        for (const Case& c : cases) {
            const test::CliRun r =
                test::run_cli(std::string(command) + " " + scene.string() + " -o " + out.string() + " " + c.flags);
            SCOPED_TRACE(std::string(command) + " " + c.flags);
            EXPECT_EQ(r.code, 2) << r.out;
            for (const std::string& n : c.needles) EXPECT_TRUE(Contains(r.out, n));
            EXPECT_FALSE(fs::exists(out));
        }
    }
}

class ShadowCli : public ::testing::Test {
protected:
    fs::path dir;
    void SetUp() override { dir = test::fresh_test_dir("shadow-cli-"); }
    fs::path write(const std::string& name, const std::string& text) {
        fs::path p = dir / name;
        std::ofstream(p) << text;
        return p;
    }
    // `glint render SCENE -o NAME.png --json FLAGS`: the JSON it prints (null on failure).
    nlohmann::json render_json(const fs::path& scene, const std::string& name, const std::string& flags) {
        const test::CliRun r = test::run_cli(
            "render " + scene.string() + " -o " + (dir / (name + ".png")).string() + " --json -q " + flags, false);
        EXPECT_EQ(r.code, 0) << r.out;
        if (r.code != 0) return nullptr;
        return nlohmann::json::parse(r.out, nullptr, false);
    }
    ImageF image(const std::string& name) {
        auto im = read_image(dir / (name + ".png"));
        if (!im.ok()) {
            ADD_FAILURE() << im.error().message;
            return {};
        }
        return std::move(im).value();
    }
};

// Visibility only scales a light's diffuse and specular terms down: a shadowed image is nowhere
// brighter than the unshadowed one; the count of pixels darker by more than 2/255 is returned.
size_t darker_pixels(const ImageF& shadowed, const ImageF& lit) {
    EXPECT_EQ(shadowed.width, lit.width);
    EXPECT_EQ(shadowed.rgba.size(), lit.rgba.size());
    size_t darker = 0, brighter = 0;
    for (size_t i = 0; i + 3 < std::min(shadowed.rgba.size(), lit.rgba.size()); i += 4) {
        bool d = false;
        for (size_t c = 0; c < 3; ++c) {
            brighter += shadowed.rgba[i + c] > lit.rgba[i + c];
            d = d || shadowed.rgba[i + c] < lit.rgba[i + c] - 2.0f / 255;
        }
        darker += d;
    }
    EXPECT_EQ(brighter, 0u) << "a shadow made a pixel brighter";
    return darker;
}

TEST_F(ShadowCli, FlagsReachTheRenderSettings) {
    const fs::path scene = write("s.json", scene_text(""));
    const nlohmann::json j = render_json(scene, "flags",
                                         "--shadows --shadow-resolution 64 --shadow-filter smooth --shadow-bias 2.5 "
                                         "--shadow-slope-bias 0 --area-shadows shared");
    ASSERT_TRUE(j.is_object());
    ASSERT_TRUE(j.contains("shadows")) << j.dump();
    const nlohmann::json want = {{"all", true},     {"lights", {0, 1}},   {"resolution", 64}, {"bias", 2.5},
                                 {"slope_bias", 0}, {"filter", "smooth"}, {"area", "shared"}};
    EXPECT_EQ(j["shadows"], want) << j["shadows"].dump();
    // The flags adjust the file's settings key by key; the rest stay the file's.
    const fs::path own =
        write("own.json",
              scene_text(R"("shadows": {"all": false, "resolution": 32, "filter": "none"})", R"(, "shadows": true)"));
    const nlohmann::json k = render_json(own, "own", "--shadow-bias 3");
    ASSERT_TRUE(k.is_object());
    const nlohmann::json mixed = {{"all", false},    {"lights", {1}},    {"resolution", 32},    {"bias", 3},
                                  {"slope_bias", 1}, {"filter", "none"}, {"area", "per_sample"}};
    EXPECT_EQ(k["shadows"], mixed) << k["shadows"].dump();
}

// Without shadows the JSON says nothing about them and the image is the pure local model's;
// with them, the sphere's shadow darkens the floor and nothing gets brighter.
TEST_F(ShadowCli, ShadowsDarkenTheFloorAndOnlyWhenAsked) {
    const fs::path scene = write("s.json", scene_text(""));
    const nlohmann::json plain = render_json(scene, "plain", "");
    ASSERT_TRUE(plain.is_object());
    EXPECT_FALSE(plain.contains("shadows")) << plain.dump();
    const nlohmann::json shadowed = render_json(scene, "shadowed", "--shadows");
    ASSERT_TRUE(shadowed.is_object());
    EXPECT_TRUE(shadowed.contains("shadows"));
    // Settings flags alone leave the lights as the file says: none casts, nothing changes.
    const nlohmann::json settings = render_json(scene, "settings", "--shadow-resolution 64 --shadow-filter none");
    ASSERT_TRUE(settings.is_object());
    EXPECT_FALSE(settings.contains("shadows")) << settings.dump();
    const ImageF a = image("plain"), b = image("shadowed"), c = image("settings");
    EXPECT_GT(darker_pixels(b, a), a.rgba.size() / 4 / 50) << "the shadows darken at least 2% of the image";
    EXPECT_EQ(c.rgba, a.rgba);
}

TEST_F(ShadowCli, NoShadowsBeatsTheFile) {
    const fs::path with = write("with.json", scene_text(R"("shadows": {"resolution": 256})", R"(, "shadows": true)"));
    const fs::path without = write("without.json", scene_text(""));
    const nlohmann::json file = render_json(with, "file", "");
    ASSERT_TRUE(file.is_object());
    ASSERT_TRUE(file.contains("shadows"));
    const nlohmann::json off = render_json(with, "off", "--no-shadows");
    ASSERT_TRUE(off.is_object());
    EXPECT_FALSE(off.contains("shadows")) << off.dump();
    const nlohmann::json plain = render_json(without, "plain", "");
    ASSERT_TRUE(plain.is_object());
    const ImageF shadowed = image("file"), removed = image("off"), reference = image("plain");
    EXPECT_GT(darker_pixels(shadowed, reference), 0u) << "the file's shadows were drawn";
    EXPECT_EQ(removed.rgba, reference.rgba) << "--no-shadows renders the file as if it had none";
}

// glTF has no shadow flag: a model file casts from the command line. A floor and a square above
// it under a KHR point light; --shadows puts the square's shadow on the floor.
TEST_F(ShadowCli, GltfModelCastsWithTheShadowsFlag) {
    test::GltfBuilder g;
    const std::vector<float> xyz = {-2,    0, -2,    -2,    0, 2,    2,    0, 2,    2,    0, -2,     // floor, y = 0
                                    -0.5f, 1, -0.5f, -0.5f, 1, 0.5f, 0.5f, 1, 0.5f, 0.5f, 1, -0.5f}; // square
    std::vector<float> normals;
    for (int i = 0; i < 8; ++i) normals.insert(normals.end(), {0, 1, 0});
    const int p = g.positions(xyz);
    const int n = g.accessor(g.view(normals), 5126, 8, "VEC3");
    const int idx = g.indices({0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7});
    g.single_mesh({{"attributes", {{"POSITION", p}, {"NORMAL", n}}}, {"indices", idx}});
    g.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    g.doc["extensions"] = {
        {"KHR_lights_punctual", {{"lights", {{{"type", "point"}, {"color", {1, 1, 1}}, {"intensity", 40}}}}}}};
    g.doc["nodes"].push_back({{"translation", {0, 3, 0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    g.doc["scenes"][0]["nodes"].push_back(1);
    const fs::path model = dir / "caster.gltf";
    test::write_file(model, g.gltf());

    const std::string view = "--size 48x48 --eye 0,4,4 --target 0,0,0 --tone-map none ";
    const nlohmann::json lit = render_json(model, "lit", view);
    ASSERT_TRUE(lit.is_object());
    EXPECT_FALSE(lit.contains("shadows"));
    const nlohmann::json cast = render_json(model, "cast", view + "--shadows");
    ASSERT_TRUE(cast.is_object());
    ASSERT_TRUE(cast.contains("shadows")) << cast.dump();
    EXPECT_EQ(cast["shadows"]["lights"], nlohmann::json::array({0}));
    EXPECT_GT(darker_pixels(image("cast"), image("lit")), size_t(48 * 48 / 50));
}

} // namespace
} // namespace glint
