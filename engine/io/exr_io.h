// OpenEXR files (Debian's libopenexr-dev): written with the C++ library, read with OpenEXRCore,
// the part of OpenEXR made for untrusted input (error codes, no exceptions, size limits). Used
// through image_io.h's write_image / read_image, which pick the format; only they call these.
#pragma once

#include "io/image_io.h"

#include <glint/image.h>
#include <glint/result.h>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace glint {

// Whether `bytes` start with the EXR magic number (76 2f 31 01).
bool is_exr(const uint8_t* bytes, size_t size);

// A single-part scanline EXR with R, G, B, A channels of `type`, ZIP-compressed (lossless), data
// and display window (0,0)-(w-1,h-1), and each `text` entry as a string attribute. Values are
// stored unclamped (half rounds to nearest, and values beyond 65504 become infinity); alpha as
// given, which for a render is premultiplied as EXR expects. No timestamps: the same image gives
// the same bytes.
Result<std::vector<uint8_t>> encode_exr(const ImageF& image, ExrType type, const std::vector<ImageText>& text);

// The first part's data window size from the header in `bytes` (a prefix of the file is enough
// when it holds the whole header), checked against `limits`-style dimensions by the caller. An
// input Error names the file when the header is malformed or does not fit in `bytes`.
Result<ImageHeader> parse_exr_header(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);

// Decodes the first part: scanline or tiled (level 0), half or float channels R, G, B, A, or Y
// for grey; a missing A is 1, missing colour channels 0. Deep, subsampled, uint and
// luminance/chroma files are refused with a message saying so. Untrusted: the header is checked
// (parse_exr_header) before OpenEXRCore allocates, a truncated or corrupt chunk is an input error.
// `max_dimension`/`max_pixels` are image_io's limits.
Result<ImageF> decode_exr(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);

// The string attributes of the first part's header, in file order (what encode_exr's `text` was).
Result<std::vector<ImageText>> read_exr_text(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);

} // namespace glint
