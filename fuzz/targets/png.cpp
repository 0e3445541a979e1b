// PNG as `glint diff` reads it (libpng under glint's size checks and setjmp error handling).
#include "../targets.h"
#include "image_file.h"

namespace glint::fuzz {

int png(const uint8_t* data, size_t size) {
    read_image_bytes("i.png", data, size);
    return 0;
}

} // namespace glint::fuzz
