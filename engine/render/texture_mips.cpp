#include "render/texture_mips.h"

#include "model/texturing.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace glint {

namespace {

double linear_to_srgb(double l) { return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055; }

uint8_t to_byte(double v) { return uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

} // namespace

std::vector<MipLevel> build_mips(const TextureImage& image) {
    static const std::array<double, 256> decode = [] {
        std::array<double, 256> t{};
        for (int i = 0; i < 256; ++i) t[size_t(i)] = srgb_to_linear(i / 255.0);
        return t;
    }();
    std::vector<MipLevel> levels;
    levels.push_back({image.width, image.height, image.rgba});
    while (levels.back().width > 1 || levels.back().height > 1) {
        const MipLevel& src = levels.back();
        MipLevel dst;
        dst.width = std::max(src.width / 2, 1);
        dst.height = std::max(src.height / 2, 1);
        dst.rgba.resize(size_t(dst.width) * size_t(dst.height) * 4);
        for (int y = 0; y < dst.height; ++y)
            for (int x = 0; x < dst.width; ++x) {
                const int xs[2] = {std::min(2 * x, src.width - 1), std::min(2 * x + 1, src.width - 1)};
                const int ys[2] = {std::min(2 * y, src.height - 1), std::min(2 * y + 1, src.height - 1)};
                for (int c = 0; c < 4; ++c) {
                    double sum = 0;
                    for (int j = 0; j < 2; ++j)
                        for (int i = 0; i < 2; ++i) {
                            const uint8_t v =
                                src.rgba[(size_t(ys[j]) * size_t(src.width) + size_t(xs[i])) * 4 + size_t(c)];
                            sum += image.srgb && c < 3 ? decode[v] : v / 255.0;
                        }
                    const double mean = sum / 4.0;
                    dst.rgba[(size_t(y) * size_t(dst.width) + size_t(x)) * 4 + size_t(c)] =
                        to_byte(image.srgb && c < 3 ? linear_to_srgb(mean) : mean);
                }
            }
        levels.push_back(std::move(dst));
    }
    return levels;
}

} // namespace glint
