// Loading a scene file: a glint scene (.json) or a model (.gltf, .glb, .obj) framed with a default
// camera and lights. The extension decides (case-insensitive); any other is refused with
//   "a.stl: unknown file type .stl (expected .json, .gltf, .glb, .obj)".
//
//   auto scene = glint::load_scene_file("scenes/showcase.json");   // Result<Scene>
//   if (!scene) std::fprintf(stderr, "%s\n", scene.error().message.c_str());
//
// The Scene is validated (<glint/scene_validation.h>'s rules); errors are ErrorDomain::input_file
// and name the file and the JSON path of the field.
#pragma once

#include <glint/result.h>
#include <glint/scene.h>

#include <filesystem>
#include <string>
#include <vector>

namespace glint {

struct SceneFileOptions {
    // The defaults for values the file leaves out: glint's own, or fixed-function GL's
    // (docs/scene-format.md tabulates both).
    Compat compat = Compat::none;
};

// `warnings` (may be null) receives what a model file uses that glint does not apply.
Result<Scene> load_scene_file(const std::filesystem::path& path, const SceneFileOptions& options = {},
                              std::vector<std::string>* warnings = nullptr);

} // namespace glint
