#include "scene/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <numbers>

namespace glint {

dmat4 view_matrix(const Camera& c) { return glm::lookAtRH(c.eye, c.target, c.up); }

double ortho_half_width(const Camera& c, double aspect) { return c.xmag > 0 ? c.xmag : c.ymag * aspect; }

Viewer effective_viewer(const Camera& c, Viewer requested) {
    return c.projection == Projection::orthographic ? Viewer::infinite : requested;
}

dmat4 projection_matrix(const Camera& c, double aspect) {
    dmat4 p;
    if (c.projection == Projection::orthographic) {
        double hw = ortho_half_width(c, aspect);
        p = glm::orthoRH_ZO(-hw, hw, -c.ymag, c.ymag, c.near_plane, c.far_plane);
    } else {
        p = glm::perspectiveRH_ZO(c.fov_y_deg * std::numbers::pi / 180.0, aspect, c.near_plane, c.far_plane);
    }
    p[1][1] = -p[1][1]; // Vulkan's framebuffer y points down; keep the image upright
    return p;
}

dvec3 infinite_view_dir(const Camera& c) { return glm::normalize(c.eye - c.target); }

Ray pixel_ray(const Camera& c, int width, int height, double x, double y) {
    dvec3 forward = glm::normalize(c.target - c.eye);
    dvec3 right = glm::normalize(glm::cross(forward, c.up));
    dvec3 up = glm::cross(right, forward);
    double aspect = double(width) / double(height);
    double ndc_x = 2.0 * x / width - 1.0;
    double ndc_y = 1.0 - 2.0 * y / height;
    if (c.projection == Projection::orthographic) {
        // Starts on the near plane, as the rasterizer's clip volume does.
        dvec3 o =
            c.eye + right * (ndc_x * ortho_half_width(c, aspect)) + up * (ndc_y * c.ymag) + forward * c.near_plane;
        return {o, forward};
    }
    double t = std::tan(c.fov_y_deg * std::numbers::pi / 360.0);
    dvec3 d = forward + right * (ndc_x * t * aspect) + up * (ndc_y * t);
    return {c.eye, glm::normalize(d)};
}

} // namespace glint
