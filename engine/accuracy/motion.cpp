#include "accuracy/motion.h"

#include "scene/light_type_names.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>

namespace glint {

namespace {

std::string vec_text(dvec3 v) {
    char b[96];
    std::snprintf(b, sizeof b, "(%g, %g, %g)", v.x, v.y, v.z);
    return b;
}

bool finite(dvec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

double parameter(const MotionPath& path, int frame) { return double(frame) / double(path.frames - 1); }

} // namespace

Status check_motion(const Scene& scene, const MotionPath& path) {
    if (path.frames < 2)
        return input_error("--frames: a motion needs at least 2 frames, got " + std::to_string(path.frames));
    if (!finite(path.from) || !finite(path.to)) return input_error("--from/--to: coordinates must be finite");
    if (path.target == MotionPath::Target::light) {
        if (path.index >= scene.lights.size())
            return input_error("--move light:" + std::to_string(path.index) + ": the scene has " +
                               std::to_string(scene.lights.size()) + " light(s)");
        if (path.spin_deg != 0) return input_error("--spin: only an object can turn; a light moves along --from/--to");
        if (scene.lights[path.index].type == LightType::directional) {
            // The path interpolates directions; it must not pass through zero.
            for (int k = 0; k < path.frames; ++k) {
                double t = parameter(path, k);
                if (glm::length(path.from + (path.to - path.from) * t) < 1e-9)
                    return input_error("--from/--to: a directional light's direction passes through zero at frame " +
                                       std::to_string(k));
            }
        }
        return Ok{};
    }
    if (path.index >= scene.objects.size())
        return input_error("--move object:" + std::to_string(path.index) + ": the scene has " +
                           std::to_string(scene.objects.size()) + " object(s)");
    if (!std::isfinite(path.spin_deg)) return input_error("--spin: must be finite");
    if (!finite(path.axis) || glm::length(path.axis) < 1e-12) return input_error("--axis: must not be zero");
    if (path.spin_deg == 0 && path.from == path.to)
        return input_error("--move object: nothing moves: give --from/--to that differ, or --spin");
    return Ok{};
}

Scene scene_at_frame(const Scene& scene, const MotionPath& path, int frame) {
    Scene s = scene;
    double t = parameter(path, frame);
    dvec3 p = path.from + (path.to - path.from) * t;
    if (path.target == MotionPath::Target::light) {
        Light& l = s.lights[path.index];
        switch (l.type) {
        case LightType::directional:
            l.direction = glm::normalize(p);
            break;
        case LightType::point:
        case LightType::spot:
            l.position = p;
            break;
        case LightType::area:
            l.center = p;
            break;
        }
        return s;
    }
    Object& o = s.objects[path.index];
    dvec3 origin = dvec3(o.transform * glm::dvec4(0, 0, 0, 1));
    dmat4 turn = glm::translate(dmat4(1.0), origin) *
                 glm::rotate(dmat4(1.0), glm::radians(path.spin_deg * t), glm::normalize(path.axis)) *
                 glm::translate(dmat4(1.0), -origin);
    o.transform = glm::translate(dmat4(1.0), p) * turn * o.transform;
    return s;
}

std::string describe_motion(const Scene& scene, const MotionPath& path) {
    std::string n = std::to_string(path.index);
    if (path.target == MotionPath::Target::light) {
        const Light& l = scene.lights[path.index];
        std::string what = l.type == LightType::directional ? " direction" : "";
        return "light " + n + " (" + light_type_name(l.type) + ")" + what + " from " + vec_text(path.from) + " to " +
               vec_text(path.to) + " in " + std::to_string(path.frames) + " frames";
    }
    // The loader names an unnamed object after its place ("objects[0]"); that adds nothing here.
    const std::string& own = scene.objects[path.index].name;
    std::string name = own.empty() || own == "objects[" + n + "]" ? "" : " '" + own + "'";
    std::string d = "object " + n + name;
    if (path.from != path.to) d += " moved from " + vec_text(path.from) + " to " + vec_text(path.to);
    if (path.spin_deg != 0) {
        char b[48];
        std::snprintf(b, sizeof b, "%g", path.spin_deg);
        d += std::string(path.from != path.to ? " and" : "") + " turned " + b + " deg about " + vec_text(path.axis);
    }
    return d + " in " + std::to_string(path.frames) + " frames";
}

} // namespace glint
