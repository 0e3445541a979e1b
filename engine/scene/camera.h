// Camera matrices and pixel rays, shared by the Vulkan renderer and the CPU renderers so both see
// the same pixel centres.
#pragma once

#include <glint/scene.h>

namespace glint {

// World -> eye (right-handed, looking down -Z).
dmat4 view_matrix(const Camera& camera);
// Eye -> Vulkan clip space: y points down in the framebuffer (row 0 is the top of the image),
// depth in [0, 1].
dmat4 projection_matrix(const Camera& camera, double aspect);
// Unit vector toward the viewer for the infinite viewer: eye-space +Z in world space.
dvec3 infinite_view_dir(const Camera& camera);
// The viewer the lighting uses: an orthographic camera's eye is at infinity, so it is always the
// infinite viewer there (V constant, the only choice consistent with parallel rays); a
// perspective camera uses the scene's setting.
Viewer effective_viewer(const Camera& camera, Viewer requested);
// An orthographic camera's half-width for an image of this aspect (xmag, or ymag x aspect).
double ortho_half_width(const Camera& camera, double aspect);

struct Ray {
    dvec3 origin;
    dvec3 direction; // unit
};
// The ray through the centre of pixel (x, y) of a width x height image, row 0 at the top.
// Orthographic: the origin is on the plane through eye, the direction the view direction.
Ray pixel_ray(const Camera& camera, int width, int height, double x_centre, double y_centre);

} // namespace glint
