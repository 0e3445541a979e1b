// The light types' names as scene files, messages and reports spell them. The one table: the
// scene parser takes it as its choices, writers call light_type_name().
#pragma once

#include <glint/scene.h>

#include <initializer_list>
#include <utility>

namespace glint {

inline constexpr std::initializer_list<std::pair<const char*, LightType>> light_type_names = {
    {"directional", LightType::directional},
    {"point", LightType::point},
    {"spot", LightType::spot},
    {"area", LightType::area}};

// "directional", "point", "spot" or "area".
constexpr const char* light_type_name(LightType type) {
    for (const auto& [name, value] : light_type_names)
        if (value == type) return name;
    return "?";
}

} // namespace glint
