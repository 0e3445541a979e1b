// Reads bytes as an image file the way `glint diff` does: the header first, then the pixels.
#pragma once

#include <cstddef>
#include <cstdint>

namespace glint::fuzz {

void read_image_bytes(const char* name, const uint8_t* data, size_t size);

} // namespace glint::fuzz
