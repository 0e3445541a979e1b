// A path's extension in lower case: glint chooses every file type by extension, ignoring case
// (".PNG" is a PNG, "model.GLB" is binary glTF). The one copy of that rule.
#pragma once

#include <cctype>
#include <filesystem>
#include <string>

namespace glint {

// ".png" for "out.PNG"; "" when the name has no extension.
inline std::string lower_extension(const std::filesystem::path& path) {
    std::string e = path.extension().string();
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

} // namespace glint
