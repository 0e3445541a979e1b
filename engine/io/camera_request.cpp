#include "io/camera_request.h"

#include "io/model.h"
#include "scene/framing.h"

#include <cmath>
#include <cstdio>

namespace glint {

namespace {

std::string vec(const dvec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g", v.x, v.y, v.z);
    return buf;
}

} // namespace

ModelOptions model_camera_options(const CameraRequest& request) {
    ModelOptions o;
    if (request.pick == CameraRequest::Pick::index) o.camera_index = request.index;
    if (request.pick == CameraRequest::Pick::name) o.camera_name = request.name;
    return o;
}

Status apply_camera_request(Scene& scene, const CameraRequest& request, bool file_auto) {
    const bool from_file_auto = file_auto && request.pick == CameraRequest::Pick::file;
    const bool frame = from_file_auto || request.pick == CameraRequest::Pick::automatic;
    dvec3 lo, hi;
    if (frame) scene_bounds(scene, lo, hi);
    Camera& c = scene.camera;
    if (from_file_auto) c = default_framing(lo, hi);
    if (request.eye) c.eye = *request.eye;
    if (request.target) c.target = *request.target;
    if (request.up) c.up = *request.up;
    if (request.fov_y_deg) {
        c.fov_y_deg = *request.fov_y_deg;
        c.projection = Projection::perspective;
    }
    // The flags' values are finite and in range (checked when parsed); what remains is how they
    // combine with each other and with the file's camera.
    const std::string who = request.target ? "--target" : request.eye ? "--eye" : "camera";
    if (c.eye == c.target) {
        return input_error(who + ": the camera's eye and target must differ, both are " + vec(c.eye));
    }
    if (glm::length(glm::cross(glm::normalize(c.target - c.eye), glm::normalize(c.up))) < 1e-6) {
        return input_error(std::string(request.up ? "--up" : who) + ": up (" + vec(c.up) +
                           ") must not be parallel to the view direction (" + vec(c.target - c.eye) + ")");
    }
    if (frame) c = frame_bounds(c, lo, hi);
    return Ok{};
}

} // namespace glint
