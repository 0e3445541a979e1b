// Scene files (JSON). The format is documented in docs/scene-format.md.
#pragma once

#include <glint/result.h>
#include <glint/scene.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

namespace glint {

// Loads the model file an object names with `"mesh": "models/x.gltf"`. `resolved` is the path
// after the loader has checked it stays inside the scene's folder (no absolute path, no `..`
// escape, no URI scheme, no symbolic link out); `json_path` (e.g. `objects[3].mesh`) is for
// messages. The returned error is passed on as is, so it should name the file and the problem.
using MeshLoader = std::function<Result<std::shared_ptr<const Mesh>>(
    const std::filesystem::path& resolved, const std::string& json_path)>;

struct LoadOptions {
    Compat compat = Compat::none; // picks the defaults for values the file leaves out
    // Unset: a `mesh` object is an input error ("model files are not supported yet").
    MeshLoader mesh_loader;
};

// Parses and validates. Every error names the file, the JSON path (e.g. `lights[2].cutoff_deg`)
// and what was expected, e.g.
//   "scenes/a.json: lights[2].cutoff_deg: must be in [0, 90] or 180, got 95".
Result<Scene> load_scene(const std::filesystem::path& path, const LoadOptions& options = {});
// Same, from text; `name` stands for the file in messages and `base_dir` resolves model paths.
Result<Scene> parse_scene(const std::string& text, const std::string& name,
                          const std::filesystem::path& base_dir, const LoadOptions& options = {});

} // namespace glint
