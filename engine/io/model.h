// Model files (glTF 2.0 and Wavefront OBJ) -> plain glint objects, materials, lights and camera.
// The mapping of each format onto the lighting model is documented in docs/scene-format.md,
// "Model files"; the loaders are io/gltf_loader.cpp and io/obj_loader.cpp.
//
// Model files are untrusted input. Every loader:
// - reads only files inside the model file's own folder (no absolute path, no `..` that leaves
//   the folder, no URI scheme other than glTF's data:, no symbolic link out);
// - checks counts, sizes, offsets and indices before it allocates or reads;
// - rejects non-finite positions, unknown enum values and unsupported required features with an
//   input Error whose message starts with the file name and names the element, e.g.
//   "m.gltf: meshes[0].primitives[1]: mode POINTS is not supported; only triangles, strips and fans".
#pragma once

#include <glint/result.h>
#include <glint/scene.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace glint {

// Everything a model file contributes to a scene.
//
// Objects are MeshShape objects whose `material` indexes Model::materials. Vertex positions stay
// in the mesh's own space and `transform` is the glTF node's world matrix (identity for OBJ), so
// nodes that share a glTF mesh share one Mesh. Lights and the camera are already in model space
// (node transforms applied). bounds_min/max enclose every object's transformed positions (both
// zero when there are no objects).
struct Model {
    std::vector<Object> objects;
    std::vector<Material> materials;
    std::vector<Light> lights;
    std::vector<TextureImage> images; // decoded, only those the materials' textures use
    std::vector<Texture> textures;    // referenced by Material::base_color_texture / emissive_texture
    std::optional<Camera> camera;
    std::vector<std::string> warnings; // things ignored on purpose (textures, morph targets, ...)
    dvec3 bounds_min{0.0};
    dvec3 bounds_max{0.0};
};

struct ModelOptions {
    // Which of a glTF file's cameras becomes Model::camera. Neither set: the first camera
    // (perspective or orthographic) that a node of the scene places. Set: that camera (index into
    // the file's `cameras`, or its `name`); an error if there is none such, or no node places it.
    // OBJ files have no cameras: a request for one is an error.
    std::optional<size_t> camera_index;
    std::optional<std::string> camera_name;
};

// Loads by extension (case-insensitive): .gltf, .glb (glTF 2.0) or .obj. Any other extension is an
// input error that lists the supported ones.
Result<Model> load_model(const std::filesystem::path& path, const ModelOptions& options = {});

// ---------------------------------------------------------------------------------------------
// Shared by the loaders.

namespace model_io {

// Far above what a sensible model needs; they bound what a hostile file can make us allocate.
inline constexpr uint64_t max_file_bytes = uint64_t(512) << 20; // any one file read
inline constexpr uint64_t max_total_bytes = uint64_t(1) << 30;  // all files of one model
inline constexpr uint64_t max_vertices = uint64_t(1) << 24;     // all primitives together
inline constexpr uint64_t max_faces = uint64_t(1) << 23;        // = the scene file's limit
inline constexpr size_t max_objects = 100000;                   // = the scene file's limit
inline constexpr size_t max_lights = 1024;                      // = the scene file's limit
inline constexpr double max_coordinate = 1e12;                  // |position| after reading
inline constexpr uint64_t max_texels = uint64_t(1) << 26;       // all decoded texture images (256 MiB RGBA8)

// Why `uri` (a reference found inside a model file, already percent-decoded) may not be opened,
// or empty when it is a plain relative path that stays inside the model's folder. Lexical only.
std::string uri_problem(const std::string& uri);

// `folder / relative`, if it exists, is a regular file and, with symbolic links resolved, still
// lies inside `folder`; else the reason. `relative` must have passed uri_problem().
Result<std::filesystem::path> resolve_inside(const std::filesystem::path& folder, const std::string& relative);

// Whole file, at most max_file_bytes. Errors are runtime errors for I/O failures and input errors
// for a missing or oversized file; the message is "<name>: <what>".
Result<std::string> read_file(const std::filesystem::path& path, const std::string& name);

// Fills bounds_min/bounds_max from the objects' transformed positions.
void compute_bounds(Model& model);

} // namespace model_io

} // namespace glint
