// Image files, as glint itself uses them; the public <glint/image_io.h> is the embedder's part
// (the options, write_image by extension, read_image, read_image_text). Every writer writes to a
// temporary file in the same folder and renames it over the target, so a failed or interrupted
// write never leaves a partial file.
#pragma once

#include <glint/image.h>
#include <glint/image_io.h> // ImageText, ExrType, ImageWriteOptions; the public write_image, read_image
#include <glint/result.h>

#include "io/output_file.h" // write_file_atomic, which every writer here goes through

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace glint {

// Straight alpha from premultiplied: colour / alpha where alpha > 0, 0 where alpha is 0. Pixels
// with alpha 1 are unchanged, bit for bit.
ImageF unpremultiply(const ImageF& image);

enum class ImageFormat { png, exr, pfm };
// The format an output name asks for (.png, .exr, .pfm, any case), or an input error naming the
// path and the supported extensions.
Result<ImageFormat> image_format_for(const std::filesystem::path& path);

Status write_png(const std::filesystem::path& path, const Image8& image, int compression_level = 6,
                 const std::vector<ImageText>& text = {});
// PFM (Portable Float Map, colour "PF"): RGB float32, little-endian (scale -1), stored bottom row
// first as the format requires; alpha is dropped.
Status write_pfm(const std::filesystem::path& path, const ImageF& image);
// Writes by extension: .png (8-bit through to_image8, or 16-bit: round(clamp(v,0,1)*65535)), .exr
// (half or float, unclamped) or .pfm (float). Other extensions are input errors.
// (The ImageWriteOptions overloads are in the public header.)
Status write_image(const std::filesystem::path& path, const ImageF& image, bool srgb = false);
// The bytes write_image would write for `format`, in memory (for `glint render -o -`).
Result<std::vector<uint8_t>> encode_image(ImageFormat format, const ImageF& image, const ImageWriteOptions& options);

// read_image (public header): PNG gray, gray+alpha, RGB, RGBA and palette; EXR through exr_io.h;
// PFM "PF" and "Pf".

// The size an image file declares, from its first few KiB only (PNG IHDR, PFM header; an EXR
// header, which may be longer, from at most its first MiB), checked
// against the same limits as read_image: at most 32768 per side and 2^27 pixels (a 2 GiB float
// RGBA decode). Lets a caller refuse two images that cannot match before decoding either.
struct ImageHeader {
    int width = 0;
    int height = 0;
};
Result<ImageHeader> read_image_header(const std::filesystem::path& path);

// The PNG bytes write_png would write (RGBA8, deterministic), in memory.
Result<std::vector<uint8_t>> encode_png(const Image8& image, int compression_level = 6,
                                        const std::vector<ImageText>& text = {});

// A PNG file's bytes already in memory (a glTF texture), decoded as read_image decodes a PNG file:
// the IHDR size checked against the same limits first; `name` is what messages name.
Result<ImageF> read_png_bytes(const std::filesystem::path& name, const std::vector<uint8_t>& bytes);

// image_io's limits for untrusted images (see read_image_header), for the format readers.
Status check_image_dimensions(const std::filesystem::path& path, uint64_t width, uint64_t height);

} // namespace glint
