// The rules a Scene is held to, whether it was loaded from a file or built in code.
//
// Renderer::prepare calls validate_scene first, so a scene built in code with `material = 7`, a
// mesh index past its positions or a camera at its own target is refused with a reason instead
// of rendering black and reporting success. Loaded scenes pass by construction (the loaders
// check the same rules with the file and JSON path in the message).
#pragma once

#include <glint/result.h>
#include <glint/scene.h>

namespace glint {

// Ok, or an input error in ErrorDomain::scene naming the field as a scene file would, e.g.
//   "objects[2].material: 7 is out of range (the scene has 1 material)".
// A scene with no materials is valid: its objects (material 0) get default_material().
Status validate_scene(const Scene& scene);

// The material a scene without materials gets: a scene file's default in glint's own mode
// (kd 0.8, ka = kd, no specular, shininess 32), named "default". Equal to Material{} but for the
// name.
Material default_material();

} // namespace glint
