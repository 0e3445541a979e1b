#include "io/scene_file.h"

#include "io/file_extension.h"
#include "io/model.h"
#include "io/model_scene.h"
#include "io/scene_defaults.h"

namespace glint {

bool is_model_file(const std::filesystem::path& p) {
    const std::string e = lower_extension(p);
    return e == ".gltf" || e == ".glb" || e == ".obj";
}

Result<Scene> load_scene_file(const std::filesystem::path& path, const LoadOptions& options,
                              std::vector<std::string>* warnings) {
    if (!is_model_file(path)) {
        if (lower_extension(path) != ".json")
            return input_error(path.string() + ": unknown file type " +
                               (path.has_extension() ? path.extension().string() : "(no extension)") +
                               " (expected .json, .gltf, .glb, .obj)");
        LoadOptions with_warnings = options;
        with_warnings.warnings = warnings;
        return load_scene(path, with_warnings);
    }
    auto model = load_model(path, model_camera_options(options.camera));
    if (!model) return model.error();
    if (warnings) warnings->insert(warnings->end(), model->warnings.begin(), model->warnings.end());
    auto scene = scene_from_model(*model, path, options.camera);
    if (!scene) return scene;
    // A model file has no render section to keep: the compat mode's render defaults apply.
    SceneDefaults d = scene_defaults(options.compat);
    RenderSettings& r = scene->render;
    r.viewer = d.viewer;
    r.specular = d.specular;
    r.flat_convention = d.flat_convention;
    r.clamp_vertex_colors = d.clamp_vertex_colors;
    return scene;
}

Result<Scene> load_scene_file(const std::filesystem::path& path, const SceneFileOptions& options,
                              std::vector<std::string>* warnings) {
    LoadOptions load;
    load.compat = options.compat;
    load.camera = options.camera;
    return load_scene_file(path, load, warnings);
}

} // namespace glint
