#include "report/canvas.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace glint::canvas {

namespace {

void put(Image8& img, int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
    uint8_t* p = img.at(x, y);
    p[0] = c[0];
    p[1] = c[1];
    p[2] = c[2];
    p[3] = 255;
}

} // namespace

void fill(Image8& image, Rgb colour) { fill_rect(image, 0, 0, image.width, image.height, colour); }

void fill_rect(Image8& image, int x0, int y0, int x1, int y1, Rgb colour) {
    x0 = std::max(x0, 0), y0 = std::max(y0, 0);
    x1 = std::min(x1, image.width), y1 = std::min(y1, image.height);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) put(image, x, y, colour);
}

void line(Image8& image, double x0, double y0, double x1, double y1, Rgb colour, int width) {
    double len = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
    int steps = std::max(1, int(std::ceil(len)));
    int lo = -(width - 1) / 2, hi = width / 2;
    for (int i = 0; i <= steps; ++i) {
        double t = double(i) / steps;
        int x = int(std::lround(x0 + t * (x1 - x0))), y = int(std::lround(y0 + t * (y1 - y0)));
        for (int dy = lo; dy <= hi; ++dy)
            for (int dx = lo; dx <= hi; ++dx) put(image, x + dx, y + dy, colour);
    }
}

void disc(Image8& image, double cx, double cy, double r, Rgb colour) {
    for (int y = int(std::floor(cy - r)); y <= int(std::ceil(cy + r)); ++y)
        for (int x = int(std::floor(cx - r)); x <= int(std::ceil(cx + r)); ++x)
            if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) <= r * r) put(image, x, y, colour);
}

void blit(Image8& dst, const Image8& src, int x0, int y0) {
    for (int y = 0; y < src.height; ++y)
        for (int x = 0; x < src.width; ++x) {
            const uint8_t* p = src.at(x, y);
            put(dst, x0 + x, y0 + y, {p[0], p[1], p[2]});
        }
}

int text_width(const std::string& s, int scale) {
    std::string copy = s;
    return stb_easy_font_width(copy.data()) * scale;
}

int text(Image8& image, int x, int y, const std::string& s, Rgb colour, int scale) {
    // stb_easy_font emits axis-aligned quads on an integer grid: 4 vertices of 16 bytes (x, y, z
    // as floats, then a colour) per quad: about 270 bytes per character on average, but up to ~12
    // quads for the busiest glyphs; a short buffer silently truncates the last characters.
    std::vector<char> buffer(s.size() * 1024 + 64); // worst case ~12 quads per glyph
    std::string copy = s;
    int quads = stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, buffer.data(), int(buffer.size()));
    for (int q = 0; q < quads; ++q) {
        float xs[4], ys[4];
        for (int v = 0; v < 4; ++v) {
            std::memcpy(&xs[v], buffer.data() + (q * 4 + v) * 16, 4);
            std::memcpy(&ys[v], buffer.data() + (q * 4 + v) * 16 + 4, 4);
        }
        int qx0 = int(std::lround(*std::min_element(xs, xs + 4))),
            qx1 = int(std::lround(*std::max_element(xs, xs + 4)));
        int qy0 = int(std::lround(*std::min_element(ys, ys + 4))),
            qy1 = int(std::lround(*std::max_element(ys, ys + 4)));
        fill_rect(image, x + qx0 * scale, y + qy0 * scale, x + qx1 * scale, y + qy1 * scale, colour);
    }
    return text_width(s, scale);
}

} // namespace glint::canvas
