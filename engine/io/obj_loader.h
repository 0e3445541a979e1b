// Wavefront OBJ (+ MTL) through tinyobjloader.
//
// Polygons stay polygons (a quad is one 4-vertex face, so flat shading lights it once). One object
// per (shape, material) pair; per-corner normals split vertices where a position is used with
// several normals. MTL Ka/Kd/Ks/Ns/Ke map onto the material as they are. Contract as io/model.h.
#pragma once

#include "io/model.h"

#include <filesystem>

namespace glint {

Result<Model> load_obj(const std::filesystem::path& path);

} // namespace glint
