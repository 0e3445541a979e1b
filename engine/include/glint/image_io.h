// Image files: writing what a Renderer returns, reading images back. The extension picks the
// format (case-insensitive):
//   .png  8-bit RGBA (an ImageF is converted with to_image8, sRGB-encoded when options.srgb)
//   .pfm  float RGB (Portable Float Map; alpha dropped; an Image8 is scaled to [0,1])
// Any other extension is an input error naming the file. Every write goes to a temporary file in
// the target's folder and is renamed over it, so a failed write leaves no partial file; a target
// that exists and is not a regular file is refused. Write failures are ErrorDomain::io.
//
//   auto image = renderer->render(scene);                       // Result<Image8>
//   glint::Status s = glint::write_image("out.png", *image);    // s.error().message on failure
#pragma once

#include <glint/image.h>
#include <glint/result.h>

#include <filesystem>

namespace glint {

struct ImageWriteOptions {
    bool srgb = false;         // float images written as PNG: sRGB-encode (else clamp to [0,1] as is)
    int png_compression = 6;   // zlib level 0-9; the bytes are deterministic for a given level
};

// `options` has no default for float images, so that a two-argument call stays unambiguous
// beside glint's internal overload; pass {} for the defaults.
Status write_image(const std::filesystem::path& path, const ImageF& image, const ImageWriteOptions& options);
Status write_image(const std::filesystem::path& path, const Image8& image, const ImageWriteOptions& options = {});

// Reads PNG (8 or 16 bit, any colour type) or PFM into linear float RGBA, top row first (PNG values
// scaled to [0,1] as stored, no sRGB decoding). Untrusted input: sizes are checked before
// allocating; errors name the file (ErrorDomain::input_file).
Result<ImageF> read_image(const std::filesystem::path& path);

} // namespace glint
