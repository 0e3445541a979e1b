#include "report/heatmap.h"

#include "report/canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace glint {

namespace {

// viridis(9), the published map sampled at t = 0, 1/8, ..., 1.
constexpr uint8_t viridis9[9][3] = {
    {0x44, 0x01, 0x54}, {0x47, 0x2D, 0x7B}, {0x3B, 0x52, 0x8B}, {0x2C, 0x72, 0x8E}, {0x21, 0x90, 0x8C},
    {0x27, 0xAD, 0x81}, {0x5D, 0xC8, 0x63}, {0xAA, 0xDC, 0x32}, {0xFD, 0xE7, 0x25},
};

constexpr canvas::Rgb legend_background = {32, 32, 32};
constexpr canvas::Rgb legend_text = {230, 230, 230};

// "0", "0.0039", "1.5e-05": short labels for the scale bar.
std::string tick_label(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

} // namespace

std::array<uint8_t, 3> viridis(float t) {
    if (!(t > 0.0f)) t = 0.0f; // also NaN
    if (t > 1.0f) t = 1.0f;
    const float f = t * 8.0f;
    const int i = std::min(int(f), 7);
    const float u = f - float(i);
    std::array<uint8_t, 3> c{};
    for (int k = 0; k < 3; ++k)
        c[size_t(k)] =
            uint8_t(std::lround(float(viridis9[i][k]) + u * (float(viridis9[i + 1][k]) - float(viridis9[i][k]))));
    return c;
}

float auto_scale(const std::vector<float>& error) {
    float m = 0.0f;
    for (float e : error)
        if (std::isfinite(e)) m = std::max(m, e);
    return m > 0.0f ? m : 1.0f / 255.0f;
}

Image8 error_heatmap(const std::vector<float>& error, int width, int height, float scale_max,
                     const std::vector<uint8_t>* mask) {
    Image8 out(width, height);
    const float inv = scale_max > 0.0f ? 1.0f / scale_max : 0.0f;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const size_t i = size_t(y) * size_t(width) + size_t(x);
            const float e = error[i];
            std::array<uint8_t, 3> c = (mask && (*mask)[i]) ? heatmap_excluded
                                       : std::isinf(e)      ? heatmap_nonfinite
                                                            : viridis(e * inv);
            uint8_t* p = out.at(x, y);
            p[0] = c[0];
            p[1] = c[1];
            p[2] = c[2];
            p[3] = 255;
        }
    return out;
}

Image8 with_scale_bar(const Image8& map, float scale_max) {
    const int w = std::max(map.width, scale_bar_min_width);
    Image8 out(w, map.height + scale_bar_height);
    canvas::fill(out, legend_background);
    canvas::blit(out, map, 0, 0);

    // Bar: 8 px margins, 12 px tall, 6 px below the map; ticks under it; labels under the ticks.
    const int top = map.height + 6, bar_x0 = 8, bar_x1 = w - 8, bar_h = 12;
    for (int x = bar_x0; x < bar_x1; ++x) {
        const float t = float(x - bar_x0) / float(std::max(1, bar_x1 - 1 - bar_x0));
        canvas::fill_rect(out, x, top, x + 1, top + bar_h, viridis(t));
    }
    const int ticks = std::clamp((bar_x1 - bar_x0) / 90 + 1, 2, 6);
    for (int i = 0; i < ticks; ++i) {
        const double f = double(i) / double(ticks - 1);
        const int tx = bar_x0 + int(std::lround(f * double(bar_x1 - 1 - bar_x0)));
        canvas::fill_rect(out, tx, top + bar_h, tx + 1, top + bar_h + 4, legend_text);
        const std::string label = tick_label(f * double(scale_max));
        const int lw = canvas::text_width(label, 2);
        // Centred under the tick, kept inside the strip.
        const int lx = std::clamp(tx - lw / 2, 2, w - 2 - lw);
        canvas::text(out, lx, top + bar_h + 6, label, legend_text, 2);
    }
    return out;
}

Image8 to_display(const ImageF& image) {
    Image8 out(image.width, image.height);
    for (size_t i = 0; i < size_t(image.width) * size_t(image.height); ++i) {
        for (int c = 0; c < 3; ++c) {
            float v = image.rgba[i * 4 + size_t(c)];
            if (!std::isfinite(v)) v = 0.0f;
            out.rgba[i * 4 + size_t(c)] = uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
        }
        out.rgba[i * 4 + 3] = 255;
    }
    return out;
}

Image8 side_by_side(const ImageF& expected, const ImageF& actual, const Image8& heatmap, float scale_max) {
    constexpr int gutter = 4, label_h = 20;
    const int w = expected.width, h = expected.height;
    Image8 strip(3 * w + 2 * gutter, label_h + h);
    canvas::fill(strip, legend_background);
    const char* labels[3] = {"expected", "actual", "diff"};
    const int label_scale = w >= 100 ? 2 : 1; // "expected" is 48 font pixels wide at scale 1
    for (int i = 0; i < 3; ++i) canvas::text(strip, i * (w + gutter) + 2, 3, labels[i], legend_text, label_scale);
    canvas::blit(strip, to_display(expected), 0, label_h);
    canvas::blit(strip, to_display(actual), w + gutter, label_h);
    canvas::blit(strip, heatmap, 2 * (w + gutter), label_h);
    return with_scale_bar(strip, scale_max);
}

} // namespace glint
