#include "io/texture_decode.h"

#include "io/image_io.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace glint {

namespace {

Status check_size(const std::string& name, uint64_t w, uint64_t h) {
    if (w == 0 || h == 0 || w > uint64_t(max_texture_side) || h > uint64_t(max_texture_side) ||
        w * h > max_texture_pixels)
        return input_error(name + ": image is " + std::to_string(w) + "x" + std::to_string(h) +
                           "; a texture must be 1 to " + std::to_string(max_texture_side) + " per side and at most " +
                           std::to_string(max_texture_pixels) + " pixels");
    return Ok{};
}

bool is_png(const std::vector<uint8_t>& b) {
    static const uint8_t sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    return b.size() >= 8 && std::memcmp(b.data(), sig, 8) == 0;
}

bool is_jpeg(const std::vector<uint8_t>& b) { return b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF; }

} // namespace

Result<std::pair<int, int>> jpeg_size(const std::string& name, const std::vector<uint8_t>& b) {
    // Markers: FF xx, then (except for standalone ones) a 2-byte big-endian length that counts
    // itself. SOF0..SOF15 except DHT (C4), JPG (C8) and DAC (CC) carry the frame size.
    size_t pos = 2;
    while (pos + 4 <= b.size()) {
        if (b[pos] != 0xFF)
            return input_error(name + ": invalid JPEG file (no marker at byte " + std::to_string(pos) + ")");
        const uint8_t marker = b[pos + 1];
        if (marker == 0xFF) { // fill byte
            ++pos;
            continue;
        }
        if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {
            pos += 2;
            continue;
        }
        if (marker == 0xD9 || marker == 0xDA) break; // end of image, start of scan: no frame header before
        const size_t length = size_t(b[pos + 2]) << 8 | b[pos + 3];
        if (length < 2 || pos + 2 + length > b.size()) break;
        if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
            if (length < 8) break;
            const int h = int(b[pos + 5]) << 8 | b[pos + 6];
            const int w = int(b[pos + 7]) << 8 | b[pos + 8];
            return std::pair{w, h};
        }
        pos += 2 + length;
    }
    return input_error(name + ": invalid JPEG file (no frame header before the image data)");
}

Result<TextureImage> decode_texture_image(const std::string& name, const std::vector<uint8_t>& bytes) {
    TextureImage out;
    out.name = name;
    if (is_png(bytes)) {
        if (bytes.size() >= 24 && std::memcmp(bytes.data() + 12, "IHDR", 4) == 0) {
            auto be32 = [&](size_t at) {
                return uint64_t(bytes[at]) << 24 | uint64_t(bytes[at + 1]) << 16 | uint64_t(bytes[at + 2]) << 8 |
                       uint64_t(bytes[at + 3]);
            };
            if (Status s = check_size(name, be32(16), be32(20)); !s) return s.error();
        }
        Result<ImageF> image = read_png_bytes(name, bytes);
        if (!image) return image.error();
        out.width = image->width;
        out.height = image->height;
        out.rgba.resize(image->rgba.size());
        for (size_t i = 0; i < image->rgba.size(); ++i)
            out.rgba[i] = uint8_t(std::lround(std::clamp(image->rgba[i], 0.0f, 1.0f) * 255.0f));
        return out;
    }
    if (is_jpeg(bytes)) {
        Result<std::pair<int, int>> size = jpeg_size(name, bytes);
        if (!size) return size.error();
        if (Status s = check_size(name, uint64_t(size->first), uint64_t(size->second)); !s) return s.error();
        if (bytes.size() > size_t(INT32_MAX)) return input_error(name + ": JPEG file is too large");
        tinygltf::Image image;
        std::string err, warn;
        if (!tinygltf::LoadImageData(&image, 0, &err, &warn, size->first, size->second, bytes.data(), int(bytes.size()),
                                     nullptr) ||
            image.component != 4 || image.bits != 8 ||
            image.image.size() != size_t(size->first) * size_t(size->second) * 4)
            return input_error(name + ": invalid JPEG file (stb_image cannot decode it)");
        out.width = size->first;
        out.height = size->second;
        out.rgba = std::move(image.image);
        return out;
    }
    return input_error(name + ": unsupported image format (glint reads PNG and JPEG textures)");
}

} // namespace glint
