// Loading a scene file: a glint scene (.json) or a model (.gltf, .glb, .obj) framed with a default
// camera and lights. The extension decides (case-insensitive); any other is refused with
//   "a.stl: unknown file type .stl (expected .json, .gltf, .glb, .obj)".
//
//   auto scene = glint::load_scene_file("scenes/showcase.json");   // Result<Scene>
//   if (!scene) std::fprintf(stderr, "%s\n", scene.error().message.c_str());
//
//   glint::SceneFileOptions o;                                      // a model, framed whole
//   o.camera.pick = glint::CameraRequest::Pick::automatic;
//   auto engine = glint::load_scene_file("2CylinderEngine.glb", o);
//
// The Scene is validated (<glint/scene_validation.h>'s rules); errors are ErrorDomain::input_file
// and name the file and the JSON path of the field.
#pragma once

#include <glint/result.h>
#include <glint/scene.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace glint {

// What to do with the camera, as `glint render --camera auto|INDEX|NAME --eye X,Y,Z --target X,Y,Z
// --up X,Y,Z --fov DEG` ask (docs/scene-format.md, "Camera"). Applied before a model's default
// light rig is placed, so the rig follows the camera that is finally used.
struct CameraRequest {
    enum class Pick : uint8_t {
        file,      // the camera the file gives (a scene's own, a placed model's, or the default)
        automatic, // frame the scene's bounds from the camera's view direction
        index,     // the glTF camera `index` of the model file (or the scene's first placed model)
        name,      // the glTF camera named `name`, likewise
    };
    Pick pick = Pick::file;
    size_t index = 0;
    std::string name;
    std::optional<dvec3> eye, target, up;
    std::optional<double> fov_y_deg; // also makes an orthographic camera perspective

    bool picks_model_camera() const { return pick == Pick::index || pick == Pick::name; }
    bool overrides() const { return eye || target || up || fov_y_deg; }
};

struct SceneFileOptions {
    // The defaults for values the file leaves out: glint's own, or fixed-function GL's
    // (docs/scene-format.md tabulates both).
    Compat compat = Compat::none;
    CameraRequest camera; // default: the file's own camera (or a model's default framing)
};

// `warnings` (may be null) receives what a model file uses that glint does not apply.
Result<Scene> load_scene_file(const std::filesystem::path& path, const SceneFileOptions& options = {},
                              std::vector<std::string>* warnings = nullptr);

} // namespace glint
