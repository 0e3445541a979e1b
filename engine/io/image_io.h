// Image files. Every writer writes to a temporary file in the same folder and renames it over the
// target, so a failed or interrupted write never leaves a partial file.
#pragma once

#include <glint/image.h>
#include <glint/result.h>

#include "io/output_file.h" // write_file_atomic, which every writer here goes through

#include <cstdint>
#include <filesystem>
#include <vector>

namespace glint {

Status write_png(const std::filesystem::path& path, const Image8& image, int compression_level = 6);
// PFM (Portable Float Map, colour "PF"): RGB float32, little-endian (scale -1), stored bottom row
// first as the format requires; alpha is dropped.
Status write_pfm(const std::filesystem::path& path, const ImageF& image);
// Writes by extension: .png (8-bit, to_image8) or .pfm (float). Other extensions are input errors.
Status write_image(const std::filesystem::path& path, const ImageF& image, bool srgb = false);

// Reads PNG (8 or 16 bit; gray, gray+alpha, RGB, RGBA, palette) or PFM (PF or Pf) into linear
// float RGBA, top row first (PNG values scaled to [0,1] as stored, no sRGB decoding). Untrusted:
// sizes are checked before allocation. Errors name the file.
Result<ImageF> read_image(const std::filesystem::path& path);

// The size an image file declares, from its first few KiB only (PNG IHDR, PFM header), checked
// against the same limits as read_image: at most 32768 per side and 2^27 pixels (a 2 GiB float
// RGBA decode). Lets a caller refuse two images that cannot match before decoding either.
struct ImageHeader {
    int width = 0;
    int height = 0;
};
Result<ImageHeader> read_image_header(const std::filesystem::path& path);

// The PNG bytes write_png would write (RGBA8, deterministic), in memory.
Result<std::vector<uint8_t>> encode_png(const Image8& image, int compression_level = 6);

} // namespace glint
