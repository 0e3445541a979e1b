// Drawing into 8-bit images for reports: rectangles, lines, dots, images and text (the public
// domain stb_easy_font bitmap font from libstb-dev). Colours are RGB bytes; alpha is set opaque.
// Everything clips to the image.
#pragma once

#include <glint/image.h>

#include <array>
#include <cstdint>
#include <string>

namespace glint::canvas {

using Rgb = std::array<uint8_t, 3>;

void fill(Image8& image, Rgb colour);
// [x0, x1) x [y0, y1)
void fill_rect(Image8& image, int x0, int y0, int x1, int y1, Rgb colour);
// A line `width` pixels thick (square brush) from (x0, y0) to (x1, y1).
void line(Image8& image, double x0, double y0, double x1, double y1, Rgb colour, int width = 1);
void disc(Image8& image, double cx, double cy, double radius, Rgb colour);
void blit(Image8& dst, const Image8& src, int x, int y);

// Text with its top-left at (x, y), each font pixel a scale x scale block; returns the width.
int text(Image8& image, int x, int y, const std::string& s, Rgb colour, int scale = 1);
int text_width(const std::string& s, int scale = 1);
inline constexpr int kTextHeight = 7; // glyph height at scale 1 (without descenders)

} // namespace glint::canvas
