// glTF 2.0 (.gltf with external or data: buffers, .glb) through tinygltf.
//
// Loads the default scene (else scenes[0], else every root node): the node hierarchy with its
// matrix or TRS transforms, every mesh primitive (triangles, strips and fans; points and lines are
// an error), POSITION / NORMAL / COLOR_0, materials, perspective cameras and KHR_lights_punctual.
// The mapping is documented in docs/scene-format.md, "Model files". Contract as io/model.h.
#pragma once

#include "io/model.h"

#include <filesystem>

namespace glint {

Result<Model> load_gltf(const std::filesystem::path& path, const ModelOptions& options = {});

} // namespace glint
