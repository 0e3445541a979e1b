// Pictures of an image difference: an error heat map with a labelled scale bar, and the
// expected | actual | diff strip. Everything here is 8-bit display output (sRGB bytes).
#pragma once

#include <glint/image.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace glint {

// Viridis (van der Walt and Smith, matplotlib 2015), a perceptually uniform map that reads in
// greyscale and under the common colour-vision deficiencies. t in [0, 1] (clamped, NaN -> 0) to
// sRGB bytes. Implemented as a piecewise-linear interpolation, in sRGB, between the map's nine
// evenly spaced published samples (viridis(9): #440154 #472D7B #3B528B #2C728E #21908C #27AD81
// #5DC863 #AADC32 #FDE725); between samples it is within a few levels of the 256-entry map.
std::array<uint8_t, 3> viridis(float t);

// Colours that viridis never produces: excluded (masked) pixels, and pixels with a NaN/Inf mismatch.
inline constexpr std::array<uint8_t, 3> heatmap_excluded = {128, 128, 128};
inline constexpr std::array<uint8_t, 3> heatmap_nonfinite = {255, 255, 255};

// The heat map of a per-pixel error (metrics.h's pixel_error: +inf marks a non-finite mismatch),
// linear from 0 (dark purple) to `scale_max` (yellow; larger errors clamp). `mask` (1 = excluded)
// may be null. Same size as the image.
Image8 error_heatmap(const std::vector<float>& error, int width, int height, float scale_max,
                     const std::vector<uint8_t>* mask = nullptr);

// The scale that error_heatmap should use by default: the largest finite error, or 1/255 when
// there is none (so an identical pair shows one flat colour on a meaningful bar).
float auto_scale(const std::vector<float>& error);

// The legend strip drawn under a heat map: its height, and the narrowest width that keeps its
// labels readable. with_scale_bar(map) is max(map.width, scale_bar_min_width) wide and
// map.height + scale_bar_height tall, the map at the top left.
inline constexpr int scale_bar_height = 44;
inline constexpr int scale_bar_min_width = 240;
Image8 with_scale_bar(const Image8& map, float scale_max);

// expected | actual | diff, each at 1:1 under a label, 4-pixel gutters, scale bar below.
// Expected and actual are shown as stored (RGB clamped to [0, 1], alpha ignored, no sRGB
// encoding, as glint writes linear PNGs by default). Sizes must match.
Image8 side_by_side(const ImageF& expected, const ImageF& actual, const Image8& heatmap, float scale_max);

// An ImageF as 8-bit display bytes: RGB clamped to [0, 1], alpha forced opaque; non-finite -> 0.
Image8 to_display(const ImageF& image);

} // namespace glint
