// A motion path: one light or one object moving in small steps over a number of frames, and the
// scene at each frame. The path is given on the command line (`glint motion --move ...`), not in
// the scene file, so that one scene can be watched under several motions.
//
// Frame k of K (k = 0 .. K-1) is at t = k / (K - 1), and every moving quantity is linear in t:
// - a light: its position (point, spot; an area light's centre) goes from `from` to `to`; a
//   directional light's direction goes from `from` to `to` (normalised each frame). A spot keeps
//   its axis; only its apex moves.
// - an object: it is translated by lerp(from, to, t) in world space and turned by t * spin_deg
//   about `axis` through its own origin (the point its transform takes (0,0,0) to):
//     M(t) = T(lerp(from, to, t)) * T(o) * R(axis, t * spin_deg) * T(-o) * M
#pragma once

#include <glint/result.h>
#include <glint/scene.h>

#include <string>

namespace glint {

struct MotionPath {
    enum class Target { light, object };
    Target target = Target::light;
    size_t index = 0; // into scene.lights or scene.objects
    dvec3 from{0.0}, to{0.0};
    double spin_deg = 0; // objects only
    dvec3 axis{0, 1, 0}; // objects only; need not be unit length, must not be zero
    int frames = 60;     // >= 2
};

// Checks the path against the scene: the index exists, frames >= 2, a directional light's
// directions and a spin axis are not zero, an object path moves or turns something. Messages name
// the flag (--move, --from, --axis, --frames) that the CLI takes the value from.
Status check_motion(const Scene& scene, const MotionPath& path);

// The scene at frame k (0 <= k < path.frames); requires check_motion to have passed.
Scene scene_at_frame(const Scene& scene, const MotionPath& path, int frame);

// "light 0 (point) from (-1, 0.8, 0.4) to (1, 0.8, 0.4)" or "object 0 turned 22.5 deg about (0, 1, 0)".
std::string describe_motion(const Scene& scene, const MotionPath& path);

} // namespace glint
