// Binary glTF (.glb): the container's header and chunks, then the same as the .gltf target.
#include "../targets.h"
#include "model_file.h"

namespace glint::fuzz {

int glb(const uint8_t* data, size_t size) {
    load_model_bytes("m.glb", data, size);
    return 0;
}

} // namespace glint::fuzz
