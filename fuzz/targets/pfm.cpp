// PFM as `glint diff` reads it (glint's own header parser).
#include "../targets.h"
#include "image_file.h"

namespace glint::fuzz {

int pfm(const uint8_t* data, size_t size) {
    read_image_bytes("i.pfm", data, size);
    return 0;
}

} // namespace glint::fuzz
