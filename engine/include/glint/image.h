// Images: tightly packed RGBA, top row first, no padding. Image8 is what PNG stores; ImageF holds
// linear float colour: float renders, what EXR, PFM and 16-bit PNG files hold, and the metrics.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace glint {

struct Image8 {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba; // width*height*4

    Image8() = default;
    Image8(int w, int h) : width(w), height(h), rgba(size_t(w) * size_t(h) * 4, 0) {}
    uint8_t* at(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
    const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

struct ImageF {
    int width = 0;
    int height = 0;
    std::vector<float> rgba; // width*height*4

    ImageF() = default;
    ImageF(int w, int h) : width(w), height(h), rgba(size_t(w) * size_t(h) * 4, 0.0f) {}
    float* at(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
    const float* at(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

// Conversions. to_image8 clamps to [0,1] and rounds to nearest (v*255 + 0.5), optionally encoding
// sRGB first; the same rule the GPU's UNORM store uses, so CPU and GPU 8-bit images agree.
Image8 to_image8(const ImageF& image, bool srgb = false);
ImageF to_imagef(const Image8& image);

float srgb_encode(float linear);
float srgb_decode(float encoded);

} // namespace glint
