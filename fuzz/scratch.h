// A private folder per process for the targets whose readers take a path (model files, images,
// galleries): the input is written there, read back by glint, and the folder removed at exit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace glint::fuzz {

// The folder (created on first use, under $TMPDIR or /tmp).
const std::filesystem::path& scratch_dir();

// Writes bytes to scratch_dir() / name and returns that path.
std::filesystem::path write_scratch(const char* name, const void* data, size_t size);
inline std::filesystem::path write_scratch(const char* name, std::string_view text) {
    return write_scratch(name, text.data(), text.size());
}

} // namespace glint::fuzz
