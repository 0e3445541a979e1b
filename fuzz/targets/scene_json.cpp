// Scene JSON as `glint render scene.json` reads it: parse_scene with every field check. Model
// files are not followed (they have their own targets); a `mesh` object is then an input error.
#include "../scratch.h"
#include "../targets.h"

#include "io/scene_json.h"

#include <string>

namespace glint::fuzz {

int scene_json(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    Result<Scene> scene = parse_scene(text, "fuzz.json", scratch_dir());
    (void)scene;
    return 0;
}

} // namespace glint::fuzz
