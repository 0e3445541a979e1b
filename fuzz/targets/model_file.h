// Loads bytes as a model file of the given name in the scratch folder, as `glint render m.gltf`
// would, and touches what a renderer reads of the result.
#pragma once

#include <cstddef>
#include <cstdint>

namespace glint::fuzz {

void load_model_bytes(const char* name, const uint8_t* data, size_t size);

} // namespace glint::fuzz
