// Any file glint can render: a scene (.json) or a model (.gltf, .glb, .obj) framed with default
// camera and lights (model_scene.h). The one entry point the CLI commands use; the public
// <glint/scene_file.h> forwards here.
#pragma once

#include "io/scene_json.h"

#include <glint/result.h>
#include <glint/scene_file.h>
#include <glint/scene.h>

#include <filesystem>
#include <string>
#include <vector>

namespace glint {

bool is_model_file(const std::filesystem::path& path);

// `warnings` (may be null) receives what a model file used that glint ignores (textures, unapplied
// extensions, ...): the file's own, or, for a scene, each placed model file's once, prefixed with its path.
// No default for `options`: a call without them is the public overload (the same load).
Result<Scene> load_scene_file(const std::filesystem::path& path, const LoadOptions& options,
                              std::vector<std::string>* warnings = nullptr);

} // namespace glint
