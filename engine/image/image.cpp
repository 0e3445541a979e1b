// Conversions between float and 8-bit images, and the sRGB transfer curve.
//
// The 8-bit rule is the GPU's UNORM store: clamp to [0,1], then round to nearest with ties up
// (floor(v*255 + 0.5)). The arithmetic is done in double so the result is the exact rounding of
// the float input: a float times 255 is exact in double, so values on either side of a k+0.5
// boundary land on the right side and no float rounding moves them across it.

#include <glint/image.h>

#include <cassert>
#include <cmath>

namespace glint {

namespace {

// IEC 61966-2-1 piecewise curve, in double. Values below the linear segment's threshold
// (including negatives) use the linear segment, so the curve is odd-extended there rather than
// producing NaN from pow of a negative; NaN passes through.
double srgb_encode_d(double linear) {
    if (linear <= 0.0031308) return 12.92 * linear;
    return 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

double srgb_decode_d(double encoded) {
    if (encoded <= 0.04045) return encoded / 12.92;
    return std::pow((encoded + 0.055) / 1.055, 2.4);
}

// Clamps to [0,1]. NaN maps to 0: a NaN pixel (e.g. 0/0 in a shader) must become a defined,
// visible value rather than undefined behaviour in the integer conversion; 0 is what the GPU's
// UNORM conversion produces for NaN too.
double clamp01(double v) {
    if (!(v > 0.0)) // also catches NaN
        return 0.0;
    return v < 1.0 ? v : 1.0;
}

uint8_t quantize(double v01) {
    // v01 is in [0,1], so the result is in [0, 255.5] and floor() gives 0..255.
    return uint8_t(std::floor(v01 * 255.0 + 0.5));
}

} // namespace

float srgb_encode(float linear) { return float(srgb_encode_d(linear)); }
float srgb_decode(float encoded) { return float(srgb_decode_d(encoded)); }

Image8 to_image8(const ImageF& image, bool srgb) {
    Image8 out(image.width, image.height);
    assert(image.rgba.size() == out.rgba.size());
    const size_t n = out.rgba.size();
    for (size_t i = 0; i < n; ++i) {
        double v = clamp01(image.rgba[i]);
        // Alpha is coverage, not colour: it is never sRGB-encoded. Encoding after clamping
        // keeps the curve on its defined domain.
        const bool is_alpha = (i % 4) == 3;
        if (srgb && !is_alpha) v = clamp01(srgb_encode_d(v));
        out.rgba[i] = quantize(v);
    }
    return out;
}

ImageF to_imagef(const Image8& image) {
    ImageF out(image.width, image.height);
    assert(image.rgba.size() == out.rgba.size());
    const size_t n = out.rgba.size();
    for (size_t i = 0; i < n; ++i) out.rgba[i] = float(image.rgba[i]) / 255.0f; // as stored: no sRGB decoding
    return out;
}

} // namespace glint
