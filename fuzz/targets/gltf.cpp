// glTF 2.0 (.gltf) through glint's checks and tinygltf, as `glint render m.gltf` reads it.
#include "../targets.h"
#include "model_file.h"

namespace glint::fuzz {

int gltf(const uint8_t* data, size_t size) {
    load_model_bytes("m.gltf", data, size);
    return 0;
}

} // namespace glint::fuzz
