// Applying a CameraRequest (<glint/scene_file.h>: what `--camera auto|INDEX|NAME` and
// `--eye/--target/--up/--fov` ask of the camera). The loaders apply it before they set the default
// light rig, so the rig sits in the frame of the camera that is finally used.
#pragma once

#include <glint/result.h>
#include <glint/scene.h>
#include <glint/scene_file.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace glint {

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
