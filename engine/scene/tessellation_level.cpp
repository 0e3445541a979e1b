#include "scene/tessellation_level.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace glint {

Shape retessellate(const Shape& shape, int level) {
    if (level <= 0) return shape;
    Shape out = shape;
    std::visit(
        [&](auto& s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, SphereShape> || std::is_same_v<T, TorusShape>) {
                s.segments = 2 * level;
                s.rings = level;
            } else if constexpr (std::is_same_v<T, CylinderShape> || std::is_same_v<T, DiskShape>) {
                s.segments = 2 * level;
            } else if constexpr (std::is_same_v<T, IcosphereShape>) {
                s.subdivisions = std::clamp(int(std::lround(std::log2(std::max(1.0, level / 2.0)))), 0, 7);
            } else if constexpr (std::is_same_v<T, PlaneShape>) {
                s.subdivisions = std::max(1, level / 2);
            } else if constexpr (std::is_same_v<T, CubeShape>) {
                s.subdivisions = std::max(1, level / 8);
            } else if constexpr (std::is_same_v<T, TeapotShape>) {
                s.tessellation = std::max(1, level / 4);
            }
        },
        out);
    return out;
}

bool has_tessellation_level(const Shape& shape) {
    return !std::holds_alternative<MeshShape>(shape) && !std::holds_alternative<ZigzagShape>(shape);
}

uint64_t shape_face_count(const Shape& shape) {
    auto u = [](int v) { return uint64_t(std::max(v, 0)); };
    return std::visit(
        [&](const auto& s) -> uint64_t {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, SphereShape> || std::is_same_v<T, TorusShape>)
                return u(s.segments) * u(s.rings);
            else if constexpr (std::is_same_v<T, IcosphereShape>)
                return uint64_t(20) << (2 * std::clamp(s.subdivisions, 0, 20));
            else if constexpr (std::is_same_v<T, PlaneShape>)
                return u(s.subdivisions) * u(s.subdivisions);
            else if constexpr (std::is_same_v<T, CubeShape>)
                return 6 * u(s.subdivisions) * u(s.subdivisions);
            else if constexpr (std::is_same_v<T, CylinderShape>)
                return 3 * u(s.segments); // side quads, caps at worst as fans
            else if constexpr (std::is_same_v<T, TeapotShape>)
                return 32 * u(s.tessellation) * u(s.tessellation);
            else if constexpr (std::is_same_v<T, ZigzagShape>)
                return 2 * u(s.folds);
            else if constexpr (std::is_same_v<T, DiskShape>)
                return u(s.segments);
            else
                return s.mesh ? uint64_t(s.mesh->face_count()) : 0;
        },
        shape);
}

} // namespace glint
