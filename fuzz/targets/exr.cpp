// EXR as `glint diff` reads it (glint's header check, then OpenEXRCore).
#include "../targets.h"
#include "image_file.h"

namespace glint::fuzz {

int exr(const uint8_t* data, size_t size) {
    read_image_bytes("i.exr", data, size);
    return 0;
}

} // namespace glint::fuzz
