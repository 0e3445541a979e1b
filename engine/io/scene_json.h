// Scene files (JSON). The format is documented in docs/scene-format.md.
#pragma once

#include "io/camera_request.h"
#include "io/model.h"

#include <glint/result.h>
#include <glint/scene.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace glint {

// Loads the model file an object names with `"mesh": "models/x.gltf"`. `resolved` is the path
// after the scene loader has checked it stays inside the scene's folder (no absolute path, no `..`
// escape, no URI scheme, no symbolic link out); `json_path` (e.g. `objects[3].mesh`) is for
// messages; `options` carries the object's `camera` choice. The returned error is passed on as
// is, so it should name the file and the problem. load_model (io/model.h) is the usual one.
using ModelLoader = std::function<Result<Model>(const std::filesystem::path& resolved, const std::string& json_path,
                                                const ModelOptions& options)>;

struct LoadOptions {
    Compat compat = Compat::none; // picks the defaults for values the file leaves out
    // Unset: parse_scene treats a `mesh` object as an input error (it cannot load model files);
    // load_scene uses load_model.
    ModelLoader model_loader;
    // The command line's camera choice and overrides; they win over the file's camera. An index
    // or name picks that glTF camera of a model file, or of the first model a scene places.
    CameraRequest camera;
    // Unset: placed model files' warnings (ignored textures, unapplied extensions, ...) are
    // dropped. Set: each model file's warnings are appended once per file, as "<model>: <warning>".
    std::vector<std::string>* warnings = nullptr;
};

// Parses and validates. Every error names the file, the JSON path (e.g. `lights[2].cutoff_deg`)
// and what was expected, e.g.
//   "scenes/a.json: lights[2].cutoff_deg: must be in [0, 90] or 180, got 95".
Result<Scene> load_scene(const std::filesystem::path& path, const LoadOptions& options = {});
// Same, from text; `name` stands for the file in messages and `base_dir` resolves model paths.
// Unlike load_scene, parse_scene loads no model file unless options.model_loader is set.
Result<Scene> parse_scene(const std::string& text, const std::string& name, const std::filesystem::path& base_dir,
                          const LoadOptions& options = {});

} // namespace glint
