// The JSON types of a glTF 2.0 document, checked before tinygltf sees it.
//
// tinygltf skips a field of the wrong JSON type silently (`"pbrMetallicRoughness": ["not an
// object"]` loads as a default material), which would render a wrong image with exit 0. Every
// field glTF 2.0 defines for the objects glint reads or skips (asset, scenes, nodes, meshes and
// primitives, accessors and sparse, bufferViews, buffers, materials and texture infos, cameras,
// images, textures, samplers, skins, animations) must have the type the specification gives it:
// objects, arrays (with typed elements), strings, booleans, numbers, and non-negative integers for
// indices and counts. Unknown fields stay allowed (the specification allows them); every value in
// an `extensions` object must be an object.
#pragma once

#include "io/json_reader.h"

namespace glint {

// Throws json_io::FieldError naming the first wrong field by its JSON path, e.g.
// "materials[0].pbrMetallicRoughness": "expected an object, got [\"not an object\"]".
void check_gltf_types(const json_io::Json& doc);

} // namespace glint
