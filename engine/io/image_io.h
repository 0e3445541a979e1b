// Image files. Every writer writes to a temporary file in the same folder and renames it over the
// target, so a failed or interrupted write never leaves a partial file.
#pragma once

#include <glint/image.h>
#include <glint/result.h>

#include <filesystem>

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

// Writes bytes to path atomically (temporary + rename). Errors name the file.
Status write_file_atomic(const std::filesystem::path& path, const void* data, size_t size);

} // namespace glint
