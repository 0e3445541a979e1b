// SHA-256 (FIPS 180-4), for naming inputs in provenance: `sha256sum scene.json` prints the same
// digest, so a reader can check which file made an image.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace glint {

std::array<uint8_t, 32> sha256(const void* data, size_t size);
// The digest as 64 lower-case hex digits.
std::string sha256_hex(const void* data, size_t size);

} // namespace glint
