// Cameras that frame geometry: the default view of a model file, `--camera auto` and a scene
// file's "camera": "auto". Shared so that all of them frame the same way.
#pragma once

#include <glint/scene.h>

namespace glint {

// The direction toward the eye that a framing without a view of its own uses: from the front
// (+Z), above and to the right, along (1, 0.8, 2) normalized.
dvec3 default_toward_eye();
// The default framing's vertical field of view, in degrees.
inline constexpr double default_framing_fov_y_deg = 40;

// `from` moved back so that the bounding sphere of [lo, hi] fills the image height with a 10%
// margin: its view direction (target - eye), up, fov and projection are kept; target becomes the
// sphere's centre and near/far hug the sphere. Orthographic: ymag becomes 1.1 x the radius
// (xmag 0, from the image's aspect). An empty box (lo > hi) or a point frames a unit sphere.
Camera frame_bounds(const Camera& from, const dvec3& lo, const dvec3& hi);

// The default framing: a perspective camera with default_framing_fov_y_deg, looking along
// -default_toward_eye(), up +Y, framing [lo, hi].
Camera default_framing(const dvec3& lo, const dvec3& hi);

// The world-space box around every object of the scene as drawn (shapes tessellated,
// transforms applied); lo > hi when nothing is drawn.
void scene_bounds(const Scene& scene, dvec3& lo, dvec3& hi);

} // namespace glint
