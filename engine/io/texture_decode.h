// Texture images of model files (glTF images[i]), untrusted: PNG through image_io's libpng reader,
// JPEG through Debian's libtinygltf (its built-in stb_image), each only after the size the header
// declares has passed the texture limits below, so no file can make a decoder allocate more.
#pragma once

#include <glint/result.h>
#include <glint/scene.h>

#include <cstdint>
#include <string>
#include <vector>

namespace glint {

inline constexpr int max_texture_side = 8192;                     // per side
inline constexpr uint64_t max_texture_pixels = uint64_t(1) << 24; // per image (64 MiB as RGBA8)

// Decodes `bytes` (a PNG or JPEG file) into RGBA8 (16-bit PNGs rounded to 8 bits). `name` is what
// messages start with, e.g. "model.gltf: images[2] (tex.png)". Input error for anything else, a
// corrupt file, or a size over the limits.
Result<TextureImage> decode_texture_image(const std::string& name, const std::vector<uint8_t>& bytes);

// The width and height a JPEG declares in its first frame header (SOFn), or an error; reads
// markers only.
Result<std::pair<int, int>> jpeg_size(const std::string& name, const std::vector<uint8_t>& bytes);

} // namespace glint
