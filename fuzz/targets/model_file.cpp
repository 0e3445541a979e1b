#include "model_file.h"

#include "../scratch.h"

#include "io/model.h"
#include "scene/world.h"

namespace glint::fuzz {

void load_model_bytes(const char* name, const uint8_t* data, size_t size) {
    Result<Model> model = load_model(write_scratch(name, data, size));
    if (!model) return;
    // The geometry a renderer would build: normals, transforms, triangulation. Bounded by the
    // loaders' vertex and face limits; small inputs make small meshes.
    Scene scene;
    scene.objects = model->objects;
    scene.materials = model->materials;
    if (scene.materials.empty()) scene.materials.push_back(Material{});
    for (Object& o : scene.objects) o.material = 0;
    WorldMesh world = build_world(scene);
    (void)world;
}

} // namespace glint::fuzz
