// Image files. Every writer writes to a temporary file in the same folder and renames it over the
// target, so a failed or interrupted write never leaves a partial file.
#pragma once

#include <glint/image.h>
#include <glint/result.h>

#include "io/output_file.h" // write_file_atomic, which every writer here goes through

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace glint {

// Text stored with an image: PNG tEXt chunks (iTXt, UTF-8, for values that are not printable
// ASCII), EXR string attributes. PFM has no place for it. Keys are 1-79 printable ASCII characters
// without leading, trailing or double spaces (PNG's keyword rule).
struct ImageText {
    std::string key;
    std::string value;
};

// EXR channel type: half (16-bit float, 11 significant bits, at most 65504) or float (32-bit).
enum class ExrType { half, float32 };

// How write_image / encode_image store an ImageF.
struct ImageWriteOptions {
    bool srgb = false;          // PNG: encode sRGB (8 and 16 bit); EXR and PFM are linear always
    int png_depth = 8;          // 8 or 16 bits per channel, RGBA
    int png_compression = 6;    // zlib level 0-9
    ExrType exr_type = ExrType::half;
    // The colour is premultiplied by alpha (a render with a transparent background, whose MSAA
    // edges blend with (0,0,0,0)). PNG stores straight alpha, so PNG output divides it out; EXR
    // stores premultiplied colour, as EXR readers expect.
    bool premultiplied = false;
    std::vector<ImageText> text; // PNG and EXR; not PFM
};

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
Status write_image(const std::filesystem::path& path, const ImageF& image, bool srgb = false);
Status write_image(const std::filesystem::path& path, const ImageF& image, const ImageWriteOptions& options);
// The bytes write_image would write for `format`, in memory (for `glint render -o -`).
Result<std::vector<uint8_t>> encode_image(ImageFormat format, const ImageF& image, const ImageWriteOptions& options);

// Reads PNG (8 or 16 bit; gray, gray+alpha, RGB, RGBA, palette), EXR (exr_io.h: half or float,
// scanline or tiled) or PFM (PF or Pf) into linear
// float RGBA, top row first (PNG values scaled to [0,1] as stored, no sRGB decoding). Untrusted:
// sizes are checked before allocation. Errors name the file.
Result<ImageF> read_image(const std::filesystem::path& path);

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

// The text an image file carries (PNG tEXt and uncompressed iTXt chunks, EXR string attributes),
// in file order; empty for PFM and for files without any. Errors as read_image's.
Result<std::vector<ImageText>> read_image_text(const std::filesystem::path& path);

// image_io's limits for untrusted images (see read_image_header), for the format readers.
Status check_image_dimensions(const std::filesystem::path& path, uint64_t width, uint64_t height);

} // namespace glint
