#include "accuracy/configuration.h"

#include "model/punctual.h"
#include "scene/world.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace glint {

Scene apply_configuration(const Scene& scene, const Configuration& c) {
    Scene s = scene;
    set_scene_shading(s, c.shading);
    if (c.tessellation > 0)
        for (Object& o : s.objects) o.shape = retessellate(o.shape, c.tessellation);
    if (c.area_samples > 0) s.render.area_samples = c.area_samples;
    return s;
}

std::string shading_summary(const Scene& scene) {
    int count[3] = {0, 0, 0};
    for (const Object& o : scene.objects) ++count[int(shading_of(scene, o))];
    int modes = (count[0] > 0) + (count[1] > 0) + (count[2] > 0);
    if (modes <= 1) {
        for (Shading s : {Shading::flat, Shading::gouraud, Shading::phong})
            if (count[int(s)] > 0) return shading_name(s);
        return shading_name(scene.render.shading);
    }
    std::string out = "mixed (";
    for (Shading s : {Shading::flat, Shading::gouraud, Shading::phong})
        if (count[int(s)] > 0)
            out += (out.size() > 7 ? ", " : "") + std::to_string(count[int(s)]) + " " + shading_name(s);
    return out + ")";
}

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
    case Shading::flat:
        evaluations = 3.0 * double(w.triangle_count());
        break;
    case Shading::gouraud:
        evaluations = double(w.positions.size());
        break;
    case Shading::phong:
        evaluations = covered_pixels;
        break;
    }
    return evaluations * std::max(lights, 1.0) + 0.1 * covered_pixels + double(w.triangle_count());
}

} // namespace glint
