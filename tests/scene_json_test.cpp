// Scene file loading: exact values for good files, and for bad ones the JSON path and the words of
// the message a user reads (docs/scene-format.md is the contract).
#include "io/scene_json.h"
#include "io/scene_defaults.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace glint {
namespace {

namespace fs = std::filesystem;

Result<Scene> parse(const std::string& text, const LoadOptions& options = {}) {
    return parse_scene(text, "t.json", "scenes", options);
}

// The message of a scene that must fail (empty, with a test failure, if it parses).
std::string error_of(const std::string& text, const LoadOptions& options = {}) {
    Result<Scene> scene = parse(text, options);
    if (scene.ok()) {
        ADD_FAILURE() << "expected an error for: " << text;
        return "";
    }
    EXPECT_EQ(scene.error().kind, ErrorKind::input);
    return scene.error().message;
}

Scene scene_of(const std::string& text, const LoadOptions& options = {}) {
    Result<Scene> scene = parse(text, options);
    if (!scene.ok()) {
        ADD_FAILURE() << scene.error().message;
        return {};
    }
    return std::move(scene).value();
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

const char* const sphere = R"({"shape": {"type": "sphere"}})";

// A minimal scene with `extra` (",\"key\": value" pairs) added at the top level.
std::string scene_with(const std::string& extra) {
    return std::string(R"({"objects": [)") + sphere + "]" + extra + "}";
}
std::string with_light(const std::string& light) { return scene_with(R"(, "lights": [)" + light + "]"); }
std::string with_object(const std::string& object) { return R"({"objects": [)" + object + "]}"; }
std::string with_shape(const std::string& shape) { return with_object(R"({"shape": )" + shape + "}"); }

void expect_vec3(const dvec3& actual, const dvec3& expected, double tolerance = 0) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

// ---------------------------------------------------------------------------------------------
// Good files

TEST(SceneJson, ParsesIssueExampleWithExactValues) {
    Scene s = scene_of(R"({
      "camera": {"eye": [0,2,6], "target": [0,1,0], "up": [0,1,0], "fov_y_deg": 40, "near": 0.1, "far": 100},
      "image": {"width": 640, "height": 480, "background": [0.05,0.05,0.08]},
      "render": {"shading": "gouraud", "specular": "blinn", "viewer": "infinite", "msaa": 4,
                 "two_sided": true, "flat_convention": "provoking", "gouraud_specular": false,
                 "clamp_vertex_colors": true, "area_samples": 12, "srgb": true, "light_culling": false,
                 "light_cutoff": 1.5, "exposure": -1.5, "tone_map": "aces"},
      "ambient": [0.2,0.2,0.2],
      "materials": {"red": {"ka": [0.3,0.08,0.06], "kd": [0.8,0.2,0.15], "ks": [0.6,0.6,0.6], "ke": 0.1, "shininess": 40}},
      "objects": [
        {"shape": {"type": "sphere", "radius": 1, "segments": 64, "rings": 32}, "translate": [0,1,0], "material": "red"},
        {"name": "floor", "shape": {"type": "plane", "size": 8, "subdivisions": 16}, "material": "red",
         "normals": "average", "crease_deg": 30}
      ],
      "lights": [
        {"type": "point", "position": [3,5,4], "diffuse": [0.9,0.9,0.9], "specular": [0.9,0.9,0.9], "attenuation": [1,0,0.01]},
        {"type": "spot", "position": [-3,4,2], "direction": [0,-2,0], "cutoff_deg": 20, "exponent": 8, "diffuse": [0.6,0.5,0.3]},
        {"type": "directional", "direction": [0,0,-3], "diffuse": [0.25,0.3,0.45]},
        {"type": "area", "shape": "rect", "center": [0,4,0], "u": [2,0,0], "v": [0,0,0.2], "samples": [8,1], "pattern": "grid", "diffuse": [1,1,1]}
      ]
    })");
    EXPECT_EQ(s.source, fs::path("t.json"));
    expect_vec3(s.camera.eye, {0, 2, 6});
    expect_vec3(s.camera.target, {0, 1, 0});
    expect_vec3(s.camera.up, {0, 1, 0});
    EXPECT_EQ(s.camera.fov_y_deg, 40);
    EXPECT_EQ(s.camera.near_plane, 0.1);
    EXPECT_EQ(s.camera.far_plane, 100);

    EXPECT_EQ(s.render.width, 640);
    EXPECT_EQ(s.render.height, 480);
    expect_vec3(s.render.background, {0.05, 0.05, 0.08});
    EXPECT_EQ(s.render.shading, Shading::gouraud);
    EXPECT_EQ(s.render.specular, SpecularModel::blinn);
    EXPECT_EQ(s.render.viewer, Viewer::infinite);
    EXPECT_EQ(s.render.msaa, 4);
    EXPECT_TRUE(s.render.two_sided);
    EXPECT_EQ(s.render.flat_convention, FlatConvention::provoking);
    EXPECT_FALSE(s.render.gouraud_specular);
    EXPECT_TRUE(s.render.clamp_vertex_colors);
    EXPECT_EQ(s.render.area_samples, 12);
    EXPECT_TRUE(s.render.srgb);
    EXPECT_FALSE(s.render.light_culling);
    EXPECT_EQ(s.render.light_cutoff, 1.5);
    EXPECT_EQ(s.render.exposure, -1.5);
    EXPECT_EQ(s.render.tone_map, ToneMap::aces);
    expect_vec3(s.global_ambient, dvec3(0.2));

    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "red");
    expect_vec3(s.materials[0].ka, {0.3, 0.08, 0.06});
    expect_vec3(s.materials[0].kd, {0.8, 0.2, 0.15});
    expect_vec3(s.materials[0].ks, dvec3(0.6));
    expect_vec3(s.materials[0].ke, dvec3(0.1));
    EXPECT_EQ(s.materials[0].shininess, 40);

    ASSERT_EQ(s.objects.size(), 2u);
    const auto& ball = std::get<SphereShape>(s.objects[0].shape);
    EXPECT_EQ(ball.radius, 1);
    EXPECT_EQ(ball.segments, 64);
    EXPECT_EQ(ball.rings, 32);
    EXPECT_EQ(s.objects[0].name, "objects[0]");
    EXPECT_EQ(s.objects[0].transform, glm::translate(dmat4(1.0), dvec3(0, 1, 0)));
    EXPECT_EQ(s.objects[0].material, 0u);
    EXPECT_EQ(s.objects[0].normals, NormalMode::automatic);
    const auto& floor = std::get<PlaneShape>(s.objects[1].shape);
    EXPECT_EQ(floor.size, 8);
    EXPECT_EQ(floor.subdivisions, 16);
    EXPECT_EQ(s.objects[1].name, "floor");
    EXPECT_EQ(s.objects[1].normals, NormalMode::average);
    EXPECT_EQ(s.objects[1].crease_deg, 30);
    EXPECT_EQ(s.objects[1].transform, dmat4(1.0));

    ASSERT_EQ(s.lights.size(), 4u);
    const Light& point = s.lights[0];
    EXPECT_EQ(point.type, LightType::point);
    expect_vec3(point.position, {3, 5, 4});
    expect_vec3(point.ambient, dvec3(0));
    expect_vec3(point.diffuse, dvec3(0.9));
    expect_vec3(point.specular, dvec3(0.9));
    expect_vec3(point.attenuation, {1, 0, 0.01});
    EXPECT_EQ(point.range, 0);

    const Light& spot = s.lights[1];
    EXPECT_EQ(spot.type, LightType::spot);
    EXPECT_EQ(spot.spot_form, SpotForm::gl);
    expect_vec3(spot.direction, {0, -1, 0}); // normalized on load
    EXPECT_EQ(spot.cutoff_deg, 20);
    EXPECT_EQ(spot.exponent, 8);
    expect_vec3(spot.diffuse, {0.6, 0.5, 0.3});
    expect_vec3(spot.specular, dvec3(1)); // GL LIGHT0 default
    expect_vec3(spot.attenuation, {1, 0, 0});

    const Light& sun = s.lights[2];
    EXPECT_EQ(sun.type, LightType::directional);
    expect_vec3(sun.direction, {0, 0, -1});

    const Light& tube = s.lights[3];
    EXPECT_EQ(tube.type, LightType::area);
    EXPECT_EQ(tube.area_shape, AreaShape::rect);
    expect_vec3(tube.center, {0, 4, 0});
    expect_vec3(tube.u, {2, 0, 0});
    expect_vec3(tube.v, {0, 0, 0.2});
    EXPECT_EQ(tube.samples_u, 8);
    EXPECT_EQ(tube.samples_v, 1);
    EXPECT_EQ(tube.pattern, SamplePattern::grid);
}

TEST(SceneJson, AppliesGlintDefaultsToAMinimalScene) {
    Scene s = scene_of(scene_with(""));
    expect_vec3(s.camera.eye, {0, 0, 5});
    expect_vec3(s.camera.target, {0, 0, 0});
    expect_vec3(s.camera.up, {0, 1, 0});
    EXPECT_EQ(s.camera.fov_y_deg, 45);
    EXPECT_EQ(s.render.width, 512);
    EXPECT_EQ(s.render.height, 512);
    expect_vec3(s.render.background, dvec3(0));
    EXPECT_EQ(s.render.shading, Shading::phong);
    EXPECT_EQ(s.render.specular, SpecularModel::phong);
    EXPECT_EQ(s.render.viewer, Viewer::local);
    EXPECT_EQ(s.render.flat_convention, FlatConvention::centroid);
    EXPECT_FALSE(s.render.clamp_vertex_colors);
    EXPECT_EQ(s.render.msaa, 1);
    EXPECT_EQ(s.render.exposure, 0.0);
    EXPECT_EQ(s.render.tone_map, ToneMap::none);
    // The struct's defaults are the file's (an embedder's Scene renders as a minimal file does).
    EXPECT_EQ(s.render.exposure, RenderSettings{}.exposure);
    EXPECT_EQ(s.render.tone_map, RenderSettings{}.tone_map);
    expect_vec3(s.global_ambient, dvec3(0.05));
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "default");
    expect_vec3(s.materials[0].kd, dvec3(0.8));
    expect_vec3(s.materials[0].ka, dvec3(0.8)); // ka = kd in glint's defaults
    expect_vec3(s.materials[0].ks, dvec3(0));
    expect_vec3(s.materials[0].ke, dvec3(0));
    EXPECT_EQ(s.materials[0].shininess, 32);
    EXPECT_TRUE(s.lights.empty()); // no lights is allowed
    EXPECT_EQ(s.objects[0].material, 0u);
}

TEST(SceneJson, MaterialKaDefaultsToItsKd) {
    Scene s = scene_of(scene_with(R"(, "materials": {"m": {"kd": [0.1, 0.2, 0.3]}})"));
    expect_vec3(s.materials[0].ka, {0.1, 0.2, 0.3});
    expect_vec3(s.materials[0].kd, {0.1, 0.2, 0.3});
}

TEST(SceneJson, CompatGlUsesFixedFunctionDefaults) {
    Scene s = scene_of(scene_with(R"(, "materials": {"m": {"kd": [0.1, 0.2, 0.3]}})"), {Compat::gl, {}});
    expect_vec3(s.global_ambient, dvec3(0.2));
    expect_vec3(s.materials[0].ka, dvec3(0.2));
    expect_vec3(s.materials[0].kd, {0.1, 0.2, 0.3});
    EXPECT_EQ(s.materials[0].shininess, 0);
    EXPECT_EQ(s.render.viewer, Viewer::infinite);
    EXPECT_EQ(s.render.specular, SpecularModel::blinn);
    EXPECT_EQ(s.render.flat_convention, FlatConvention::provoking);
    EXPECT_TRUE(s.render.clamp_vertex_colors);

    Scene d = scene_of(scene_with(""), {Compat::gl, {}});
    expect_vec3(d.materials[0].ka, dvec3(0.2));
    expect_vec3(d.materials[0].kd, dvec3(0.8));
}

TEST(SceneJson, CompatGlKeepsExplicitValuesButForcesBlinn) {
    Scene s = scene_of(scene_with(R"(, "ambient": 0.5,
        "render": {"viewer": "local", "specular": "phong", "flat_convention": "centroid", "clamp_vertex_colors": false},
        "materials": {"m": {"ka": 0.4, "shininess": 7}})"),
                       {Compat::gl, {}});
    expect_vec3(s.global_ambient, dvec3(0.5));
    EXPECT_EQ(s.render.viewer, Viewer::local);
    EXPECT_EQ(s.render.specular, SpecularModel::blinn); // GL has no (R.V)^n
    EXPECT_EQ(s.render.flat_convention, FlatConvention::centroid);
    EXPECT_FALSE(s.render.clamp_vertex_colors);
    expect_vec3(s.materials[0].ka, dvec3(0.4));
    EXPECT_EQ(s.materials[0].shininess, 7);
}

TEST(SceneJson, DefaultsTableMatchesTheDocumentedValues) {
    SceneDefaults glint = scene_defaults(Compat::none);
    SceneDefaults gl = scene_defaults(Compat::gl);
    EXPECT_FALSE(glint.material_ka.has_value());
    ASSERT_TRUE(gl.material_ka.has_value());
    expect_vec3(*gl.material_ka, dvec3(0.2));
    EXPECT_EQ(glint.material_shininess, 32);
    EXPECT_FALSE(glint.specular_forced);
    EXPECT_TRUE(gl.specular_forced);
}

TEST(SceneJson, ObjectsWithoutMaterialUseTheFirstInFileOrder) {
    Scene s = scene_of(R"({"materials": {"zeta": {}, "alpha": {}},
        "objects": [{"shape": {"type": "cube"}}, {"shape": {"type": "cube"}, "material": "alpha"}]})");
    ASSERT_EQ(s.materials.size(), 2u);
    EXPECT_EQ(s.materials[0].name, "zeta");
    EXPECT_EQ(s.objects[0].material, 0u);
    EXPECT_EQ(s.objects[1].material, 1u);
}

TEST(SceneJson, AcceptsUnderscoreCommentKeysAnywhere) {
    Scene s = scene_of(R"({"_comment": "top", "objects": [{"_note": 1, "shape": {"type": "disk", "_x": []}}]})");
    EXPECT_EQ(s.objects.size(), 1u);
}

TEST(SceneJson, AcceptsIntegralFloatsForIntegers) {
    Scene s = scene_of(scene_with(R"(, "image": {"width": 256.0, "height": 128})"));
    EXPECT_EQ(s.render.width, 256);
}

TEST(SceneJson, ParsesEveryShapeTypeWithItsParameters) {
    Scene s = scene_of(R"({"objects": [
        {"shape": {"type": "icosphere", "radius": 2, "subdivisions": 3}},
        {"shape": {"type": "cube", "size": 3, "subdivisions": 2}},
        {"shape": {"type": "cylinder", "radius": 0.3, "height": 2, "segments": 12, "caps": false}},
        {"shape": {"type": "torus", "major_radius": 2, "minor_radius": 0.5, "segments": 40, "rings": 20}},
        {"shape": {"type": "teapot", "size": 1.5, "tessellation": 6}},
        {"shape": {"type": "zigzag", "width": 5, "depth": 2, "amplitude": 0.25, "folds": 6}},
        {"shape": {"type": "disk", "radius": 0.7, "segments": 9}}
    ]})");
    ASSERT_EQ(s.objects.size(), 7u);
    auto ico = std::get<IcosphereShape>(s.objects[0].shape);
    EXPECT_EQ(ico.radius, 2);
    EXPECT_EQ(ico.subdivisions, 3);
    auto cube = std::get<CubeShape>(s.objects[1].shape);
    EXPECT_EQ(cube.size, 3);
    EXPECT_EQ(cube.subdivisions, 2);
    auto cyl = std::get<CylinderShape>(s.objects[2].shape);
    EXPECT_EQ(cyl.radius, 0.3);
    EXPECT_EQ(cyl.height, 2);
    EXPECT_EQ(cyl.segments, 12);
    EXPECT_FALSE(cyl.caps);
    auto torus = std::get<TorusShape>(s.objects[3].shape);
    EXPECT_EQ(torus.major_radius, 2);
    EXPECT_EQ(torus.minor_radius, 0.5);
    EXPECT_EQ(torus.segments, 40);
    EXPECT_EQ(torus.rings, 20);
    auto teapot = std::get<TeapotShape>(s.objects[4].shape);
    EXPECT_EQ(teapot.size, 1.5);
    EXPECT_EQ(teapot.tessellation, 6);
    auto zz = std::get<ZigzagShape>(s.objects[5].shape);
    EXPECT_EQ(zz.width, 5);
    EXPECT_EQ(zz.depth, 2);
    EXPECT_EQ(zz.amplitude, 0.25);
    EXPECT_EQ(zz.folds, 6);
    auto disk = std::get<DiskShape>(s.objects[6].shape);
    EXPECT_EQ(disk.radius, 0.7);
    EXPECT_EQ(disk.segments, 9);
}

// ---------------------------------------------------------------------------------------------
// Document-level errors

TEST(SceneJson, ReportsSyntaxErrorWithLineAndColumn) {
    std::string m = error_of("{\n  \"objects\": [\n    {\"shape\": tru}\n  ]\n}");
    EXPECT_TRUE(Contains(m, "t.json:3:"));
    EXPECT_TRUE(Contains(m, "invalid JSON"));
    EXPECT_TRUE(Contains(m, "invalid literal"));
    EXPECT_FALSE(Contains(m, "json.exception"));
}

TEST(SceneJson, ReportsEmptyTextAsSyntaxError) { EXPECT_TRUE(Contains(error_of(""), "t.json:1:1: invalid JSON")); }

TEST(SceneJson, ReportsTrailingCommaAtItsColumn) {
    EXPECT_TRUE(Contains(error_of(R"({"objects": [],})"), "t.json:1:16: invalid JSON"));
}

TEST(SceneJson, RejectsNumberOverflow) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "ambient": 1e400)")), "invalid JSON: number overflow"));
}

TEST(SceneJson, RejectsDuplicateKeys) {
    std::string m = error_of(R"({"materials": {"red": {}, "red": {"kd": 1}}, "objects": []})");
    EXPECT_TRUE(Contains(m, "t.json: materials.red: duplicate key"));
    m = error_of(R"({"objects": [{"shape": {"type": "sphere", "radius": 1, "radius": 2}}]})");
    EXPECT_TRUE(Contains(m, "t.json: objects[0].shape.radius: duplicate key"));
}

TEST(SceneJson, RejectsDeepNesting) {
    std::string text = R"({"_deep": )" + std::string(100, '[') + std::string(100, ']') + "}";
    EXPECT_TRUE(Contains(error_of(text), "nested deeper than 64 levels"));
}

TEST(SceneJson, RejectsNonObjectRoot) {
    EXPECT_EQ(error_of("[1, 2]"), "t.json: expected a scene (a JSON object), got [1,2]");
}

TEST(SceneJson, RejectsUnknownTopLevelKeyWithSuggestion) {
    EXPECT_EQ(error_of(scene_with(R"(, "light": [])")), "t.json: light: unknown field; did you mean lights?");
}

TEST(SceneJson, RejectsUnknownKeyWithoutCloseMatchListingFields) {
    std::string m = error_of(scene_with(R"(, "image": {"width": 10, "zzzzzz": 1})"));
    EXPECT_TRUE(Contains(m, "image.zzzzzz: unknown field; expected one of width, height, background"));
}

TEST(SceneJson, RejectsMissingObjects) {
    EXPECT_EQ(error_of("{}"), "t.json: objects: missing; a scene needs at least one object");
}

TEST(SceneJson, RejectsEmptyObjects) {
    EXPECT_EQ(error_of(R"({"objects": []})"), "t.json: objects: a scene needs at least one object, got []");
}

TEST(SceneJson, RejectsObjectsThatIsNotAnArray) {
    EXPECT_TRUE(Contains(error_of(R"({"objects": {}})"), "objects: expected an array of objects, got {}"));
}

// ---------------------------------------------------------------------------------------------
// camera

TEST(SceneJson, RejectsFovOutsideOpenRange) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"fov_y_deg": 180})")),
                         "camera.fov_y_deg: must be in (0, 180), got 180"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"fov_y_deg": 0})")),
                         "camera.fov_y_deg: must be in (0, 180), got 0"));
}

TEST(SceneJson, RejectsNonPositiveNear) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"near": 0})")), "camera.near: must be in (0, "));
}

TEST(SceneJson, RejectsFarNotBeyondNear) {
    std::string m = error_of(scene_with(R"(, "camera": {"near": 5, "far": 2})"));
    EXPECT_TRUE(Contains(m, "camera.far: camera.far must be > camera.near, got near 5 and far 2"));
}

TEST(SceneJson, RejectsEyeEqualToTarget) {
    std::string m = error_of(scene_with(R"(, "camera": {"eye": [1,2,3], "target": [1,2,3]})"));
    EXPECT_TRUE(Contains(m, "camera.target: camera.eye and camera.target must differ"));
}

TEST(SceneJson, RejectsUpParallelToViewDirection) {
    std::string m = error_of(scene_with(R"(, "camera": {"eye": [0,0,5], "up": [0,0,-2]})"));
    EXPECT_TRUE(Contains(m, "camera.up: must not be parallel to the view direction"));
    // Looking straight down with the default up names the default.
    m = error_of(scene_with(R"(, "camera": {"eye": [0,10,0]})"));
    EXPECT_TRUE(Contains(m, "camera.up: must not be parallel"));
    EXPECT_TRUE(Contains(m, "default up is [0, 1, 0]"));
}

TEST(SceneJson, RejectsVectorOfWrongLengthOrType) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"eye": [0,1]})")),
                         "camera.eye: expected an array of 3 numbers, got [0,1]"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"eye": [0,"1",2]})")),
                         "camera.eye[1]: expected a number, got \"1\""));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"fov_y_deg": "45"})")),
                         "camera.fov_y_deg: expected a number, got \"45\""));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"fov_y_deg": true})")),
                         "camera.fov_y_deg: expected a number, got true"));
}

TEST(SceneJson, RejectsHugeCoordinates) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"eye": [0,0,1e300]})")),
                         "camera.eye[2]: must be in [-1000000, 1000000], got 1e+300"));
}

TEST(SceneJson, RejectsUnknownCameraFieldWithSuggestion) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"fov": 30})")), "camera.fov: unknown field"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"targt": [0,0,0]})")),
                         "camera.targt: unknown field; did you mean target?"));
}

// ---------------------------------------------------------------------------------------------
// image and render

TEST(SceneJson, RejectsImageSizeOutOfRange) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "image": {"width": 0})")),
                         "image.width: must be an integer in [1, 16384], got 0"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "image": {"height": 16385})")),
                         "image.height: must be an integer in [1, 16384], got 16385"));
}

TEST(SceneJson, RejectsFractionalImageSize) {
    EXPECT_TRUE(
        Contains(error_of(scene_with(R"(, "image": {"width": 10.5})")), "image.width: expected an integer, got 10.5"));
}

TEST(SceneJson, RejectsNegativeBackground) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "image": {"background": [0, -0.1, 0]})")),
                         "image.background[1]: must be in [0, 1000000], got -0.1"));
}

TEST(SceneJson, RejectsMsaaOtherThanOneOrFour) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "render": {"msaa": 2})")), "render.msaa: must be 1 or 4, got 2"));
    EXPECT_TRUE(
        Contains(error_of(scene_with(R"(, "render": {"msaa": 8})")), "render.msaa: must be an integer in [1, 4]"));
}

TEST(SceneJson, RejectsUnknownShadingListingAllowedValues) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "render": {"shading": "smooth"})")),
                         "render.shading: expected one of flat|gouraud|phong, got \"smooth\""));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "render": {"viewer": "far"})")),
                         "render.viewer: expected one of local|infinite"));
}

TEST(SceneJson, RejectsBadExposureAndToneMapNamingTheField) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "render": {"tone_map": "filmic"})")),
                         "render.tone_map: expected one of none|khr-pbr-neutral|aces"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "render": {"exposure": 33})")), "render.exposure"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "render": {"exposure": "bright"})")), "render.exposure"));
}

TEST(SceneJson, RejectsNonBooleanFlags) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "render": {"two_sided": 1})")),
                         "render.two_sided: expected true or false, got 1"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "render": {"srgb": "yes"})")),
                         "render.srgb: expected true or false, got \"yes\""));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "render": {"light_cutoff": -1})")), "render.light_cutoff"));
}

TEST(SceneJson, RejectsAreaSamplesOverrideOutOfRange) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "render": {"area_samples": 5000})")),
                         "render.area_samples: must be an integer in [0, 4096]"));
}

TEST(SceneJson, RejectsNegativeGlobalAmbient) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "ambient": -1)")), "ambient: must be in [0, 1000000], got -1"));
}

// ---------------------------------------------------------------------------------------------
// materials

TEST(SceneJson, RejectsUnknownMaterialWithSuggestion) {
    std::string m = error_of(R"({"materials": {"red": {}, "blue": {}},
        "objects": [{"shape": {"type": "sphere"}, "material": "bleu"}]})");
    EXPECT_EQ(m, "t.json: objects[0].material: unknown material \"bleu\"; did you mean blue? (defined: blue, red)");
}

TEST(SceneJson, RejectsMaterialNameWhenNoneAreDefined) {
    std::string m = error_of(with_object(R"({"shape": {"type": "sphere"}, "material": "red"})"));
    EXPECT_TRUE(Contains(m, "objects[0].material: unknown material \"red\" (defined: default)"));
}

TEST(SceneJson, RejectsMaterialsThatIsNotAnObject) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "materials": [{"kd": 1}])")),
                         "materials: expected an object of named materials"));
}

TEST(SceneJson, RejectsMaterialFieldsOutOfRange) {
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "materials": {"m": {"shininess": -1}})")),
                         "materials.m.shininess: must be in [0, 10000], got -1"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "materials": {"m": {"kd": [1, 2]}})")),
                         "materials.m.kd: expected a colour ([r, g, b] or one number for grey), got [1,2]"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "materials": {"m": {"kdd": 1}})")),
                         "materials.m.kdd: unknown field; did you mean kd?"));
}

// ---------------------------------------------------------------------------------------------
// shapes

TEST(SceneJson, RejectsMissingShapeType) {
    EXPECT_TRUE(
        Contains(error_of(with_shape(R"({"radius": 1})")), "objects[0].shape.type: missing; a shape needs a type"));
}

TEST(SceneJson, RejectsUnknownShapeTypeListingAllowed) {
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "cone"})")),
                         "objects[0].shape.type: expected one of sphere|icosphere|plane|cube|cylinder|torus|"
                         "teapot|zigzag|disk, got \"cone\""));
}

TEST(SceneJson, RejectsParameterOfAnotherShape) {
    EXPECT_TRUE(
        Contains(error_of(with_shape(R"({"type": "sphere", "size": 2})")), "objects[0].shape.size: unknown field"));
}

TEST(SceneJson, RejectsNonPositiveRadius) {
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "sphere", "radius": 0})")),
                         "objects[0].shape.radius: must be in (0, 1000000], got 0"));
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "disk", "radius": -2})")),
                         "objects[0].shape.radius: must be in (0, 1000000], got -2"));
}

TEST(SceneJson, RejectsTooFewSegmentsAndRings) {
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "sphere", "segments": 2})")),
                         "objects[0].shape.segments: must be an integer in [3, 65536], got 2"));
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "sphere", "rings": 1})")),
                         "objects[0].shape.rings: must be an integer in [2, 65536], got 1"));
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "torus", "rings": 2})")),
                         "objects[0].shape.rings: must be an integer in [3, 65536], got 2"));
}

TEST(SceneJson, RejectsSubdivisionsOutOfRange) {
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "plane", "subdivisions": 0})")),
                         "objects[0].shape.subdivisions: must be an integer in [1, 4096], got 0"));
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "cube", "subdivisions": 5000})")),
                         "objects[0].shape.subdivisions: must be an integer in [1, 4096], got 5000"));
}

TEST(SceneJson, RejectsNonBooleanCaps) {
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "cylinder", "caps": "no"})")),
                         "objects[0].shape.caps: expected true or false, got \"no\""));
}

TEST(SceneJson, RejectsTessellationAboveTheFaceLimit) {
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "sphere", "segments": 65536, "rings": 65536})")),
                         "objects[0].shape: tessellation too fine: 4294967296 faces, at most 4194304 per shape"));
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "icosphere", "subdivisions": 9})")),
                         "objects[0].shape: tessellation too fine"));
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "plane", "subdivisions": 4096})")),
                         "objects[0].shape: tessellation too fine"));
}

TEST(SceneJson, RejectsSceneFaceTotalAboveTheLimit) {
    std::string big = R"({"shape": {"type": "plane", "subdivisions": 2048}})"; // 4194304 faces each
    std::string m = error_of(R"({"objects": [)" + big + "," + big + "," + big + "]}");
    EXPECT_TRUE(Contains(m, "objects[2].shape: the scene's objects have 12582912 faces in all, at most 8388608"));
}

TEST(SceneJson, RejectsTorusWhoseTubeIsNotThinnerThanItsRing) {
    EXPECT_TRUE(Contains(error_of(with_shape(R"({"type": "torus", "major_radius": 1, "minor_radius": 1})")),
                         "objects[0].shape.minor_radius: minor_radius must be < major_radius"));
}

TEST(SceneJson, RejectsObjectWithoutShapeOrWithBoth) {
    EXPECT_TRUE(Contains(error_of(with_object(R"({"material": "default"})")),
                         "objects[0].shape: missing; an object needs a shape (or a mesh)"));
    EXPECT_TRUE(Contains(error_of(with_object(R"({"shape": {"type": "cube"}, "mesh": "a.obj"})")),
                         "objects[0].mesh: an object has a shape or a mesh, not both"));
    EXPECT_TRUE(Contains(error_of(with_object(R"({"shap": {"type": "cube"}})")),
                         "objects[0].shap: unknown field; did you mean shape?"));
}

TEST(SceneJson, RejectsUnknownNormalModeAndCreaseOutOfRange) {
    EXPECT_TRUE(Contains(error_of(with_object(R"({"shape": {"type": "cube"}, "normals": "smooth"})")),
                         "objects[0].normals: expected one of auto|average|face, got \"smooth\""));
    EXPECT_TRUE(Contains(error_of(with_object(R"({"shape": {"type": "cube"}, "crease_deg": 200})")),
                         "objects[0].crease_deg: must be in [0, 180], got 200"));
    Scene s = scene_of(with_object(R"({"shape": {"type": "cube"}, "normals": "face"})"));
    EXPECT_EQ(s.objects[0].normals, NormalMode::face);
}

// ---------------------------------------------------------------------------------------------
// transforms

dvec3 apply(const dmat4& m, dvec3 p) { return dvec3(m * glm::dvec4(p, 1.0)); }

TEST(SceneJson, ComposesScaleThenRotateThenTranslate) {
    Scene s = scene_of(with_object(R"({"shape": {"type": "cube"}, "translate": [10, 0, 0],
                                       "rotate_deg": [0, 0, 90], "scale": 2})"));
    // (1,0,0) scaled to (2,0,0), rotated 90 deg about Z to (0,2,0), moved to (10,2,0).
    expect_vec3(apply(s.objects[0].transform, {1, 0, 0}), {10, 2, 0}, 1e-12);
}

TEST(SceneJson, RotateDegAppliesXThenYThenZ) {
    Scene s = scene_of(with_object(R"({"shape": {"type": "cube"}, "rotate_deg": [90, 90, 0]})"));
    // X 90: (0,1,0) -> (0,0,1); then Y 90: (0,0,1) -> (1,0,0). (Y first would give (0,0,1).)
    expect_vec3(apply(s.objects[0].transform, {0, 1, 0}), {1, 0, 0}, 1e-12);
}

TEST(SceneJson, ScaleTakesANumberOrThreeNumbers) {
    Scene s = scene_of(with_object(R"({"shape": {"type": "cube"}, "scale": [1, 2, -3]})"));
    expect_vec3(apply(s.objects[0].transform, {1, 1, 1}), {1, 2, -3});
    EXPECT_TRUE(Contains(error_of(with_object(R"({"shape": {"type": "cube"}, "scale": "big"})")),
                         "objects[0].scale: expected a number or an array of 3 numbers, got \"big\""));
}

TEST(SceneJson, RejectsZeroScale) {
    EXPECT_TRUE(Contains(error_of(with_object(R"({"shape": {"type": "cube"}, "scale": [1, 0, 1]})")),
                         "objects[0].scale: must not be 0"));
}

TEST(SceneJson, MatrixIsColumnMajor) {
    Scene s = scene_of(with_object(R"({"shape": {"type": "cube"},
        "matrix": [2,0,0,0, 0,1,0,0, 0,0,1,0, 5,6,7,1]})"));
    expect_vec3(apply(s.objects[0].transform, {1, 1, 1}), {7, 7, 8});
}

TEST(SceneJson, RejectsMatrixCombinedWithTrs) {
    EXPECT_TRUE(Contains(error_of(with_object(R"({"shape": {"type": "cube"}, "translate": [1,0,0],
        "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]})")),
                         "objects[0].translate: cannot be combined with matrix"));
}

TEST(SceneJson, RejectsMalformedMatrices) {
    EXPECT_TRUE(Contains(error_of(with_object(R"({"shape": {"type": "cube"}, "matrix": [1,0,0,0]})")),
                         "objects[0].matrix: expected an array of 16 numbers (column-major 4x4)"));
    EXPECT_TRUE(Contains(error_of(with_object(R"({"shape": {"type": "cube"},
        "matrix": [1,0,0,1, 0,1,0,0, 0,0,1,0, 0,0,0,1]})")),
                         "objects[0].matrix: must be affine"));
    EXPECT_TRUE(Contains(error_of(with_object(R"({"shape": {"type": "cube"},
        "matrix": [1,0,0,0, 2,0,0,0, 0,0,1,0, 0,0,0,1]})")),
                         "objects[0].matrix: must be invertible"));
    EXPECT_TRUE(Contains(error_of(with_object(R"({"shape": {"type": "cube"},
        "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,null,0,1]})")),
                         "objects[0].matrix[13]: expected a number, got null"));
}

// ---------------------------------------------------------------------------------------------
// lights

TEST(SceneJson, RejectsUnknownLightTypeListingAllowed) {
    EXPECT_EQ(error_of(with_light(R"({"type": "sun", "direction": [0,-1,0]})")),
              "t.json: lights[0].type: expected one of directional|point|spot|area, got \"sun\"");
}

TEST(SceneJson, RejectsMissingLightType) {
    EXPECT_TRUE(
        Contains(error_of(with_light(R"({"position": [0,1,0]})")), "lights[0].type: missing; a light needs a type"));
}

TEST(SceneJson, RejectsMissingRequiredLightFields) {
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "directional"})")),
                         "lights[0].direction: missing; a directional light needs a direction"));
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "point"})")),
                         "lights[0].position: missing; a point light needs a position"));
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "spot", "position": [0,1,0], "cutoff_deg": 10})")),
                         "lights[0].direction: missing; a spot light needs a direction"));
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "area", "u": [1,0,0], "v": [0,0,1]})")),
                         "lights[0].center: missing; an area light needs a center"));
}

TEST(SceneJson, SuggestsTheFieldAMisspeltRequiredOneWasMeantToBe) {
    EXPECT_EQ(error_of(with_light(R"({"type": "point", "positon": [0,1,0]})")),
              "t.json: lights[0].positon: unknown field; did you mean position?");
}

TEST(SceneJson, RejectsUnknownOptionalLightFieldWithSuggestion) {
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "point", "position": [0,1,0], "atenuation": [1,0,0]})")),
                         "lights[0].atenuation: unknown field; did you mean attenuation?"));
}

TEST(SceneJson, RejectsFieldOfAnotherLightType) {
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "point", "position": [0,1,0], "cutoff_deg": 20})")),
                         "lights[0].cutoff_deg: not a field of a point light (only spot lights have it)"));
    EXPECT_TRUE(Contains(
        error_of(with_light(R"({"type": "directional", "direction": [0,-1,0], "attenuation": [1,0,0]})")),
        "lights[0].attenuation: not a field of a directional light (only point and spot and area lights have it)"));
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "point", "position": [0,1,0], "direction": [0,-1,0]})")),
                         "lights[0].direction: not a field of a point light"));
}

TEST(SceneJson, RejectsZeroDirection) {
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "directional", "direction": [0,0,0]})")),
                         "lights[0].direction: must not be the zero vector, got [0,0,0]"));
}

TEST(SceneJson, ColorAndIntensitySetDiffuseAndSpecular) {
    Scene s =
        scene_of(with_light(R"({"type": "point", "position": [0,1,0], "color": [1, 0.5, 0.25], "intensity": 2})"));
    expect_vec3(s.lights[0].diffuse, {2, 1, 0.5});
    expect_vec3(s.lights[0].specular, {2, 1, 0.5});
    expect_vec3(s.lights[0].ambient, dvec3(0));
    Scene w = scene_of(with_light(R"({"type": "point", "position": [0,1,0], "intensity": 3})"));
    expect_vec3(w.lights[0].diffuse, dvec3(3));
}

TEST(SceneJson, RejectsColorTogetherWithDiffuse) {
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "point", "position": [0,1,0], "color": 1, "diffuse": 1})")),
                         "lights[0].diffuse: give either color + intensity or ambient/diffuse/specular, not both"));
}

TEST(SceneJson, RejectsNegativeAttenuation) {
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "point", "position": [0,1,0], "attenuation": [1,-0.5,0]})")),
                         "lights[0].attenuation[1]: must be in [0, 1000000], got -0.5"));
}

TEST(SceneJson, RejectsAttenuationThatSumsToZero) {
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "point", "position": [0,1,0], "attenuation": [0,0,0]})")),
                         "lights[0].attenuation: a + b + c must be > 0"));
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "point", "position": [0,1,0], "attenuation": [1,0]})")),
                         "lights[0].attenuation: expected [a, b, c]"));
}

TEST(SceneJson, RejectsNegativeRange) {
    EXPECT_TRUE(Contains(error_of(with_light(R"({"type": "point", "position": [0,1,0], "range": -1})")),
                         "lights[0].range: must be in [0, 1000000], got -1"));
}

std::string spot(const std::string& cone) {
    return with_light(R"({"type": "spot", "position": [0,3,0], "direction": [0,-1,0], )" + cone + "}");
}

TEST(SceneJson, RejectsCutoffOutsideRange) {
    EXPECT_EQ(error_of(spot(R"("cutoff_deg": 95)")), "t.json: lights[0].cutoff_deg: must be in [0, 90] or 180, got 95");
    EXPECT_TRUE(Contains(error_of(spot(R"("cutoff_deg": -1)")), "must be in [0, 90] or 180, got -1"));
    EXPECT_TRUE(Contains(error_of(spot(R"("cutoff_deg": "20")")), "lights[0].cutoff_deg: expected a number"));
    EXPECT_EQ(scene_of(spot(R"("cutoff_deg": 180)")).lights[0].cutoff_deg, 180);
    EXPECT_EQ(scene_of(spot(R"("cutoff_deg": 90)")).lights[0].cutoff_deg, 90);
}

TEST(SceneJson, RejectsNegativeSpotExponent) {
    EXPECT_TRUE(Contains(error_of(spot(R"("cutoff_deg": 30, "exponent": -1)")),
                         "lights[0].exponent: must be in [0, 10000], got -1"));
}

TEST(SceneJson, RejectsSpotWithoutCone) {
    EXPECT_TRUE(Contains(error_of(spot(R"("diffuse": 1)")),
                         "lights[0].cutoff_deg: missing; a spot light needs cutoff_deg (GL cone) or outer_cone_deg"));
}

TEST(SceneJson, SmoothConeSetsSpotForm) {
    Light l = scene_of(spot(R"("inner_cone_deg": 10, "outer_cone_deg": 30)")).lights[0];
    EXPECT_EQ(l.spot_form, SpotForm::smooth);
    EXPECT_EQ(l.inner_cone_deg, 10);
    EXPECT_EQ(l.outer_cone_deg, 30);
    Light d = scene_of(spot(R"("outer_cone_deg": 30)")).lights[0];
    EXPECT_EQ(d.inner_cone_deg, 0);
}

TEST(SceneJson, RejectsSmoothConeOutOfOrderOrRange) {
    EXPECT_TRUE(
        Contains(error_of(spot(R"("inner_cone_deg": 30, "outer_cone_deg": 30)")),
                 "lights[0].inner_cone_deg: inner_cone_deg must be < outer_cone_deg, got inner 30 and outer 30"));
    EXPECT_TRUE(
        Contains(error_of(spot(R"("outer_cone_deg": 91)")), "lights[0].outer_cone_deg: must be in (0, 90], got 91"));
    EXPECT_TRUE(Contains(error_of(spot(R"("inner_cone_deg": -1, "outer_cone_deg": 40)")),
                         "lights[0].inner_cone_deg: must be in [0, 90), got -1"));
}

TEST(SceneJson, RejectsMixedConeForms) {
    EXPECT_TRUE(Contains(error_of(spot(R"("cutoff_deg": 30, "outer_cone_deg": 40)")),
                         "lights[0].outer_cone_deg: a spot light has either the GL cone"));
}

std::string area(const std::string& fields) {
    return with_light(R"({"type": "area", "center": [0,4,0], )" + fields + "}");
}

TEST(SceneJson, ParsesAreaLightShapesAndPatterns) {
    Light disk =
        scene_of(area(R"("shape": "disk", "u": [1,0,0], "v": [0,0,1], "samples": 9, "pattern": "low-discrepancy")"))
            .lights[0];
    EXPECT_EQ(disk.area_shape, AreaShape::disk);
    EXPECT_EQ(disk.pattern, SamplePattern::low_discrepancy);
    EXPECT_EQ(disk.samples_u * disk.samples_v, 9);
    Light line = scene_of(area(R"("shape": "line", "u": [4,0,0], "samples": 16, "pattern": "corners")")).lights[0];
    EXPECT_EQ(line.area_shape, AreaShape::line);
    EXPECT_EQ(line.samples_u, 16);
    EXPECT_EQ(line.samples_v, 1);
    EXPECT_EQ(line.pattern, SamplePattern::corners);
}

TEST(SceneJson, DefaultAreaSampleCounts) {
    Light rect = scene_of(area(R"("u": [1,0,0], "v": [0,0,1])")).lights[0];
    EXPECT_EQ(rect.samples_u, 4);
    EXPECT_EQ(rect.samples_v, 4);
    Light line = scene_of(area(R"("shape": "line", "u": [1,0,0])")).lights[0];
    EXPECT_EQ(line.samples_u, 8);
    EXPECT_EQ(line.samples_v, 1);
}

TEST(SceneJson, SplitsOneSampleCountByTheRectAspect) {
    Light l = scene_of(area(R"("u": [4,0,0], "v": [0,0,1], "samples": 16)")).lights[0];
    EXPECT_EQ(l.samples_u, 8);
    EXPECT_EQ(l.samples_v, 2);
}

TEST(SceneJson, RejectsBadAreaSampleCounts) {
    EXPECT_TRUE(Contains(error_of(area(R"("u": [1,0,0], "v": [0,0,1], "samples": 0)")),
                         "lights[0].samples: must be an integer in [1, 4096], got 0"));
    EXPECT_TRUE(Contains(error_of(area(R"("u": [1,0,0], "v": [0,0,1], "samples": [8, 0])")),
                         "lights[0].samples[1]: must be an integer in [1, 4096], got 0"));
    EXPECT_TRUE(Contains(error_of(area(R"("u": [1,0,0], "v": [0,0,1], "samples": [128, 64])")),
                         "lights[0].samples: nu * nv must be <= 4096, got 8192"));
    EXPECT_TRUE(Contains(error_of(area(R"("shape": "line", "u": [1,0,0], "samples": [4, 1])")),
                         "lights[0].samples: a line light takes one count"));
    EXPECT_TRUE(Contains(error_of(area(R"("u": [1,0,0], "v": [0,0,1], "samples": "many")")),
                         "lights[0].samples: expected a count or [nu, nv], got \"many\""));
}

TEST(SceneJson, RejectsBadAreaGeometry) {
    EXPECT_TRUE(Contains(error_of(area(R"("shape": "line", "u": [1,0,0], "v": [0,0,1])")),
                         "lights[0].v: a line light has only u"));
    EXPECT_TRUE(Contains(error_of(area(R"("u": [1,0,0], "v": [2,0,0])")), "lights[0].v: must not be parallel to u"));
    EXPECT_TRUE(Contains(error_of(area(R"("u": [1,0,0])")), "lights[0].v: missing; a rect or disk light needs v"));
    EXPECT_TRUE(Contains(error_of(area(R"("u": [0,0,0], "v": [0,0,1])")), "lights[0].u: must not be the zero vector"));
    EXPECT_TRUE(Contains(error_of(area(R"("shape": "sphere", "u": [1,0,0], "v": [0,0,1])")),
                         "lights[0].shape: expected one of rect|disk|line, got \"sphere\""));
}

TEST(SceneJson, RejectsUnknownOrUnfitSamplePattern) {
    EXPECT_TRUE(Contains(error_of(area(R"("u": [1,0,0], "v": [0,0,1], "pattern": "random")")),
                         "lights[0].pattern: expected one of grid|corners|low-discrepancy, got \"random\""));
    EXPECT_TRUE(Contains(error_of(area(R"("shape": "disk", "u": [1,0,0], "v": [0,0,1], "pattern": "corners")")),
                         "lights[0].pattern: corners needs a rect or line light"));
}

TEST(SceneJson, RejectsTooManyLightSamplesInAll) {
    std::string light = R"({"type": "area", "center": [0,4,0], "u": [1,0,0], "v": [0,0,1], "samples": [64, 64]})";
    std::string lights;
    for (int i = 0; i < 17; ++i) lights += (i ? "," : "") + light;
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "lights": [)" + lights + "]")),
                         "lights[16]: the lights expand to 69632 point samples in all, at most 65536"));
}

TEST(SceneJson, RejectsLightThatIsNotAnObject) {
    EXPECT_TRUE(Contains(error_of(with_light("42")), "lights[0]: expected a light (a JSON object), got 42"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "lights": {})")), "lights: expected an array of lights, got {}"));
}

// ---------------------------------------------------------------------------------------------
// model files

std::string mesh_object(const std::string& path) {
    return with_object(R"({"mesh": ")" + path + R"(", "translate": [0, 1, 0]})");
}

TEST(SceneJson, RejectsMeshWithoutLoader) {
    EXPECT_EQ(error_of(mesh_object("models/x.gltf")),
              "t.json: objects[0].mesh: cannot load model files here: this reader was given no model loader "
              "(LoadOptions::model_loader)");
}

// A one-triangle model with one material, one light and a camera, as a model loader returns it.
Model triangle_model() {
    Model m;
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh->add_face({0, 1, 2});
    Object o;
    o.name = "tri";
    o.shape = MeshShape{mesh, "tri"};
    o.transform = glm::translate(dmat4(1.0), dvec3(10, 0, 0));
    o.normals = NormalMode::face;
    m.objects.push_back(o);
    Material red;
    red.name = "red";
    red.kd = dvec3(1, 0, 0);
    m.materials.push_back(red);
    Light l;
    l.type = LightType::spot;
    l.position = dvec3(0, 2, 0);
    l.direction = dvec3(0, -1, 0);
    m.lights.push_back(l);
    Camera c;
    c.eye = dvec3(0, 0, 3);
    c.target = dvec3(0, 0, 0);
    m.camera = c;
    return m;
}

TEST(SceneJson, CallsModelLoaderWithThePathResolvedInTheSceneFolder) {
    LoadOptions options;
    fs::path seen;
    std::string seen_json_path;
    options.model_loader = [&](const fs::path& p, const std::string& jp, const ModelOptions&) -> Result<Model> {
        seen = p;
        seen_json_path = jp;
        return triangle_model();
    };
    Scene s = scene_of(mesh_object("models/./sub/../x.gltf"), options);
    EXPECT_EQ(seen, fs::path("scenes/models/x.gltf"));
    EXPECT_EQ(seen_json_path, "objects[0].mesh");
    ASSERT_EQ(s.objects.size(), 1u);
    const auto& shape = std::get<MeshShape>(s.objects[0].shape);
    ASSERT_TRUE(shape.mesh);
    EXPECT_EQ(shape.mesh->face_count(), 1u);
    EXPECT_EQ(shape.source, "tri");
}

TEST(SceneJson, ExpandsAModelIntoItsObjectsMaterialsLightsAndCamera) {
    LoadOptions options;
    options.model_loader = [](const fs::path&, const std::string&, const ModelOptions&) -> Result<Model> {
        return triangle_model();
    };
    // "translate": [0, 1, 0] (mesh_object) composes with the model's own translation.
    Scene s = scene_of(mesh_object("m.gltf"), options);
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.objects[0].name, "objects[0]/tri");
    expect_vec3(dvec3(s.objects[0].transform[3]), dvec3(10, 1, 0));
    EXPECT_EQ(s.objects[0].normals, NormalMode::face);
    ASSERT_EQ(s.materials.size(), 2u); // the scene's default, then the model's
    EXPECT_EQ(s.objects[0].material, 1u);
    EXPECT_EQ(s.materials[1].name, "red");
    ASSERT_EQ(s.lights.size(), 1u);
    expect_vec3(s.lights[0].position, dvec3(0, 3, 0));
    expect_vec3(s.camera.eye, dvec3(0, 1, 3)); // the scene file has no camera: the model's
    expect_vec3(s.camera.target, dvec3(0, 1, 0));
}

TEST(SceneJson, ObjectMaterialOverridesTheModelsAndFileCameraWins) {
    LoadOptions options;
    options.model_loader = [](const fs::path&, const std::string&, const ModelOptions&) -> Result<Model> {
        return triangle_model();
    };
    Scene s = scene_of(R"({"camera": {"eye": [0, 0, 9]}, "materials": {"jade": {"kd": 0.5}},
                          "objects": [{"mesh": "m.gltf", "material": "jade"}]})",
                       options);
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.objects[0].material, 0u);
    expect_vec3(s.camera.eye, dvec3(0, 0, 9));
    EXPECT_TRUE(
        Contains(error_of(R"({"camera": {"eye": [0, 0, 9]}, "objects": [{"mesh": "m.gltf", "camera": 0}]})", options),
                 "objects[0].camera: the scene file has its own \"camera\""));
}

TEST(SceneJson, PassesTheModelLoadersErrorOn) {
    LoadOptions options;
    options.model_loader = [](const fs::path& p, const std::string&, const ModelOptions&) -> Result<Model> {
        return input_error(p.generic_string() + ": accessor 3 reads past its buffer");
    };
    // The model's message, behind the scene file and the field that named the model.
    EXPECT_EQ(error_of(mesh_object("m.gltf"), options),
              "t.json: objects[0].mesh: scenes/m.gltf: accessor 3 reads past its buffer");
}

TEST(SceneJson, RejectsAbsoluteMeshPath) {
    EXPECT_TRUE(Contains(error_of(mesh_object("/etc/passwd")),
                         "objects[0].mesh: must be relative to the scene's folder; absolute paths are not allowed, "
                         "got \"/etc/passwd\""));
}

TEST(SceneJson, RejectsMeshPathEscapingTheSceneFolder) {
    EXPECT_TRUE(Contains(error_of(mesh_object("../secret.gltf")),
                         "objects[0].mesh: must stay inside the scene's folder; this `..` leaves it"));
    EXPECT_TRUE(Contains(error_of(mesh_object("models/../../secret.gltf")), "objects[0].mesh: must stay inside"));
    EXPECT_TRUE(Contains(error_of(mesh_object("models/..")), "objects[0].mesh: names the scene's folder itself"));
    // Inside the folder `..` is fine: this one reaches the no-loader error.
    EXPECT_TRUE(Contains(error_of(mesh_object("models/../x.gltf")), "cannot load model files"));
}

TEST(SceneJson, RejectsMeshUriWithScheme) {
    for (const char* uri :
         {"http://example.com/x.gltf", "file:///etc/passwd", "data:application/gltf,abc", "C:x.gltf"}) {
        EXPECT_TRUE(Contains(error_of(mesh_object(uri)), "objects[0].mesh: must be a file path relative to the "
                                                         "scene's folder; URIs such as http: or file: are not allowed"))
            << uri;
    }
}

TEST(SceneJson, RejectsBackslashAndEmptyMeshPaths) {
    EXPECT_TRUE(Contains(error_of(mesh_object(R"(models\\x.gltf)")), "objects[0].mesh: must use / as the separator"));
    EXPECT_TRUE(Contains(error_of(mesh_object("")), "objects[0].mesh: expected a path to a model file, got \"\""));
    EXPECT_TRUE(Contains(error_of(with_object(R"({"mesh": 3})")), "objects[0].mesh: expected a string, got 3"));
}

TEST(SceneJson, RejectsMeshPathLeavingThroughASymbolicLink) {
    fs::path root = fs::temp_directory_path() / ("glint_scene_json_test_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "scene");
    fs::create_directories(root / "outside");
    std::ofstream(root / "outside" / "x.gltf") << "{}";
    std::error_code ec;
    fs::create_directory_symlink(root / "outside", root / "scene" / "link", ec);
    ASSERT_FALSE(ec) << "cannot create a symbolic link: " << ec.message();
    Result<Scene> s = parse_scene(mesh_object("link/x.gltf"), "t.json", root / "scene");
    ASSERT_FALSE(s.ok());
    EXPECT_TRUE(
        Contains(s.error().message, "objects[0].mesh: resolves outside the scene's folder through a symbolic link"));
    fs::remove_all(root);
}

// ---------------------------------------------------------------------------------------------
// load_scene

TEST(SceneJson, LoadSceneReadsTheFileAndSetsSource) {
    fs::path dir = fs::temp_directory_path() / ("glint_scene_load_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fs::path file = dir / "a.json";
    std::ofstream(file) << scene_with(
        R"(, "lights": [{"type": "spot", "position": [0,1,0], "direction": [0,-1,0], "cutoff_deg": 95}])");
    Result<Scene> bad = load_scene(file);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message, file.string() + ": lights[0].cutoff_deg: must be in [0, 90] or 180, got 95");

    std::ofstream(file) << scene_with("");
    Result<Scene> good = load_scene(file);
    ASSERT_TRUE(good.ok()) << good.error().message;
    EXPECT_EQ(good->source, file);
    fs::remove_all(dir);
}

TEST(SceneJson, LoadSceneReportsAMissingFile) {
    Result<Scene> s = load_scene("no/such/scene.json");
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind, ErrorKind::input);
    EXPECT_EQ(s.error().message, "no/such/scene.json: cannot open the scene file: no such file");
}

TEST(SceneJson, OrthographicCameraTakesHeightOrHalfExtents) {
    Scene h = scene_of(scene_with(R"(, "camera": {"projection": "orthographic", "height": 3, "near": 0})"));
    EXPECT_EQ(h.camera.projection, Projection::orthographic);
    EXPECT_EQ(h.camera.ymag, 1.5);
    EXPECT_EQ(h.camera.xmag, 0); // from the image's aspect
    EXPECT_EQ(h.camera.near_plane, 0);
    Scene m = scene_of(scene_with(R"(, "camera": {"projection": "orthographic", "xmag": 4, "ymag": 2})"));
    EXPECT_EQ(m.camera.xmag, 4);
    EXPECT_EQ(m.camera.ymag, 2);
    Scene p = scene_of(scene_with(R"(, "camera": {"projection": "perspective", "fov_y_deg": 30})"));
    EXPECT_EQ(p.camera.projection, Projection::perspective);

    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"projection": "orthographic", "fov_y_deg": 30})")),
                         "camera.fov_y_deg: belongs to a perspective camera"));
    EXPECT_TRUE(
        Contains(error_of(scene_with(R"(, "camera": {"xmag": 1})")), "camera.xmag: belongs to an orthographic camera"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"projection": "orthographic", "height": 2, "ymag": 1})")),
                         "camera.ymag: cannot be combined with height"));
    EXPECT_TRUE(
        Contains(error_of(scene_with(R"(, "camera": {"projection": "orthographic", "height": -2})")), "camera.height"));
    EXPECT_TRUE(
        Contains(error_of(scene_with(R"(, "camera": {"projection": "orthographic", "near": -1})")), "camera.near"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": {"projection": "oblique"})")), "camera.projection"));
    EXPECT_TRUE(Contains(error_of(scene_with(R"(, "camera": "front")")),
                         "camera: expected a camera object or \"auto\", got \"front\""));
}

} // namespace
} // namespace glint
