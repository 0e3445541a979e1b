// A Scene around one model file, for `glint render model.gltf|.glb|.obj`.
#pragma once

#include "io/camera_request.h"
#include "io/model.h"

#include <glint/result.h>
#include <glint/scene.h>

#include <filesystem>

namespace glint {

inline constexpr ToneMap kModelLightsToneMap = ToneMap::khr_pbr_neutral;
inline constexpr double kModelLightsExposure = 0.0; // EV; the Sample Viewer's exposure 1

// The model's objects, materials and lights, with glint's defaults for what a model file does not
// say (documented in docs/scene-format.md, "Rendering a model file directly"):
// - camera: the model's, else one framing the bounds: looking at the bounding sphere's centre
//   from the front (+Z), above and to the right, along (1, 0.8, 2) normalized, fov_y 40, at the
//   distance where the sphere fills the view, near/far around the sphere;
// - lights: the model's; if it has none, a three-light rig of directional lights set in the
//   camera's frame (key from the upper left in front, fill from the right, back light from
//   behind above) and global ambient 0.1; with the model's own lights the ambient is 0.05 (the
//   scene file's default);
// - output: with the model's own lights (KHR_lights_punctual, in candela and lux) the tone map
//   kModelLightsToneMap at kModelLightsExposure and sRGB encoding, as the Khronos glTF Sample
//   Viewer shows such a file by default; with the rig, none at 0 EV, linear (a scene file's
//   defaults);
// - image 512x512, black background, Phong shading, the scene file's other render defaults.
// `camera` (the command line's --camera/--eye/...) is applied before the rig is set, so the rig
// follows it; Pick::automatic ignores the model's own camera; index/name picks were given to
// load_model already. An input error if the model has nothing to draw, or the request makes a
// degenerate camera. `source` becomes Scene::source.
Result<Scene> scene_from_model(const Model& model, const std::filesystem::path& source,
                               const CameraRequest& camera = {});

// The three-light rig above, in the frame of `camera`; also what a scene file that places a model
// and has no "lights" gets.
std::vector<Light> default_light_rig(const Camera& camera);
// The global ambient that goes with the rig.
inline constexpr double default_rig_ambient = 0.1;

} // namespace glint
