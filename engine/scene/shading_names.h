// The shading modes' names as scene files, gallery specs, suite manifests, flags and reports spell
// them. The one table: parsers take it as their choices, writers call shading_name().
#pragma once

#include <glint/scene.h>

#include <initializer_list>
#include <utility>

namespace glint {

inline constexpr std::initializer_list<std::pair<const char*, Shading>> shading_names = {
    {"flat", Shading::flat}, {"gouraud", Shading::gouraud}, {"phong", Shading::phong}};

// "flat", "gouraud" or "phong".
constexpr const char* shading_name(Shading shading) {
    for (const auto& [name, value] : shading_names)
        if (value == shading) return name;
    return "?";
}

} // namespace glint
