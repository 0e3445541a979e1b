// Mip levels of a texture image, made on the CPU so that every device samples the same texels:
// each level is the 2x2 box average of the one above (odd sizes: the last row or column is
// averaged with itself), averaged in linear values for sRGB images (decoded, averaged, encoded,
// rounded to nearest), so a level holds what the image looks like at that size. Alpha is linear.
#pragma once

#include <glint/scene.h>

#include <cstdint>
#include <vector>

namespace glint {

struct MipLevel {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

// Level 0 (the image itself) down to 1x1: floor(log2(max(width, height))) + 1 levels.
std::vector<MipLevel> build_mips(const TextureImage& image);

} // namespace glint
