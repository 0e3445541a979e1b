#include "image_file.h"

#include "../scratch.h"

#include "io/image_io.h"

#include <cstdlib>

namespace glint::fuzz {

void read_image_bytes(const char* name, const uint8_t* data, size_t size) {
    const auto path = write_scratch(name, data, size);
    Result<ImageHeader> header = read_image_header(path);
    Result<ImageF> image = read_image(path);
    // The two must agree: a header read_image refuses is refused by read_image_header too, and a
    // decoded image has the size its header declared.
    if (image && (!header || header->width != image->width || header->height != image->height)) std::abort();
    if (image && image->rgba.size() != size_t(image->width) * size_t(image->height) * 4) std::abort();
}

} // namespace glint::fuzz
