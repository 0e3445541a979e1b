// Image files: writing what a Renderer returns, reading images back. The extension picks the
// format (case-insensitive):
//   .png  RGBA, 8 or 16 bits per channel (clamped to [0, 1]; sRGB-encoded when options.srgb)
//   .exr  OpenEXR RGBA, half or float, linear and unclamped (HDR)
//   .pfm  Portable Float Map, RGB float32, linear and unclamped (alpha dropped)
// Any other extension is an input error naming the file. Every write goes to a temporary file in
// the target's folder and is renamed over it, so a failed write leaves no partial file; a target
// that exists and is not a regular file is refused. Write failures are ErrorDomain::io.
//
//   auto image = renderer->render_hdr(scene);                         // Result<ImageF>, unclamped
//   glint::ImageWriteOptions o;
//   o.exr_type = glint::ExrType::float32;
//   glint::Status s = glint::write_image("out.exr", *image, o);     // s.error().message on failure
#pragma once

#include <glint/image.h>
#include <glint/result.h>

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

// How write_image stores an image.
struct ImageWriteOptions {
    bool srgb = false;       // PNG from an ImageF: encode sRGB (8 and 16 bit); EXR and PFM are linear always
    int png_depth = 8;       // 8 or 16 bits per channel, RGBA
    int png_compression = 6; // zlib level 0-9; the bytes are deterministic for a given level
    ExrType exr_type = ExrType::half;
    // The colour is premultiplied by alpha (a render with a transparent background, whose MSAA
    // edges blend with (0,0,0,0)). PNG stores straight alpha, so PNG output divides it out; EXR
    // stores premultiplied colour, as EXR readers expect.
    bool premultiplied = false;
    std::vector<ImageText> text; // PNG and EXR; not PFM
};

// `options` has no default for float images, so that a two-argument call stays unambiguous
// beside glint's internal overload; pass {} for the defaults.
Status write_image(const std::filesystem::path& path, const ImageF& image, const ImageWriteOptions& options);
// An 8-bit image: a PNG gets its bytes as they are (`srgb` does not apply: they are encoded
// already; 16 bit scales them); EXR and PFM get them as values in [0, 1].
Status write_image(const std::filesystem::path& path, const Image8& image, const ImageWriteOptions& options = {});

// Reads PNG (8 or 16 bit, any colour type), EXR (half or float, scanline or tiled) or PFM into
// linear float RGBA, top row first (PNG values scaled to [0,1] as stored, no sRGB decoding).
// Untrusted input: sizes are checked before allocating; errors name the file
// (ErrorDomain::input_file).
Result<ImageF> read_image(const std::filesystem::path& path);

// The text an image file carries (PNG tEXt and uncompressed iTXt chunks, EXR string attributes),
// in file order; empty for PFM and for files without any. Errors as read_image's.
Result<std::vector<ImageText>> read_image_text(const std::filesystem::path& path);

} // namespace glint
