// What the command line asks of the camera: `--camera auto|INDEX|NAME` and
// `--eye/--target/--up/--fov`. The loaders apply it before they set the default light rig, so the
// rig sits in the frame of the camera that is finally used.
#pragma once

#include <glint/result.h>
#include <glint/scene.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace glint {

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

// The ModelOptions that carry an index or name pick to load_model (empty for the others).
struct ModelOptions;
ModelOptions model_camera_options(const CameraRequest& request);

// Applies the overrides to scene.camera, then, for Pick::automatic or when `file_auto` (a scene
// file's "camera": "auto", which starts from the default framing's direction unless the flags
// give one), frames the scene's bounds keeping the view direction, up, fov and projection
// (scene/framing.h). The result is checked: an eye at the target or an up along the view is an
// input error that names the flags that made it ("--target: must differ from the eye ...").
Status apply_camera_request(Scene& scene, const CameraRequest& request, bool file_auto = false);

} // namespace glint
