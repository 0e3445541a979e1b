#include "accuracy/configuration.h"

#include "model/punctual.h"
#include "scene/world.h"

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

Scene apply_configuration(const Scene& scene, const Configuration& c) {
    Scene s = scene;
    s.render.shading = c.shading;
    if (c.tessellation > 0)
        for (Object& o : s.objects) o.shape = retessellate(o.shape, c.tessellation);
    if (c.area_samples > 0) s.render.area_samples = c.area_samples;
    return s;
}

const char* shading_name(Shading s) { return s == Shading::flat ? "flat" : s == Shading::gouraud ? "gouraud" : "phong"; }

std::string configuration_label(const Configuration& c) {
    std::string s(1, char(std::toupper(shading_name(c.shading)[0])));
    s += c.tessellation > 0 ? std::to_string(c.tessellation) : "-";
    if (c.area_samples > 0) s += " s" + std::to_string(c.area_samples);
    return s;
}

double work_estimate(const Scene& s, double covered_pixels) {
    WorldMesh w = build_world(s);
    double lights = double(count_kinds(punctual_lights(s.lights, s.render.area_samples)).total());
    double evaluations = 0;
    switch (s.render.shading) {
    case Shading::flat: evaluations = 3.0 * double(w.triangle_count()); break;
    case Shading::gouraud: evaluations = double(w.positions.size()); break;
    case Shading::phong: evaluations = covered_pixels; break;
    }
    return evaluations * std::max(lights, 1.0) + 0.1 * covered_pixels + double(w.triangle_count());
}

} // namespace glint
