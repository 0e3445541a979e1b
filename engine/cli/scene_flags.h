// The flags that pick and adjust a scene, shared by render, truth, sweep and motion: --compat, --size,
// --shading, --specular, --viewer, --two-sided, --flat-convention, --no-gouraud-specular, --msaa,
// --area-samples, --srgb, --light-culling, --light-cutoff, the shadows (--shadows, --no-shadows,
// --shadow-resolution, --shadow-filter, --shadow-bias, --shadow-slope-bias, --area-shadows), and the
// camera: --camera auto|INDEX|NAME, --eye, --target, --up, --fov. Flags override the file, which is
// loaded with the --compat defaults (the camera flags are applied by the loader, before a default
// light rig is set in its frame).
#pragma once

#include "cli/args.h"

#include <glint/scene.h>

#include <vector>

namespace glint::cli {

const std::vector<OptionSpec>& scene_flag_specs();

// Checks the flags' values without a scene: a bad value is a usage error (exit 64), kept apart
// from a bad scene file (exit 65), so commands call this before loading.
Status check_scene_flags(const Args& args);

// Loads SCENE (a .json scene or a .gltf/.glb/.obj model; "-" reads a .json scene from standard
// input, whose model paths resolve from the working folder), prints a model's warnings to stderr
// unless `quiet`, and applies the flags. Any other extension is an input error naming it
// ("unknown file type .stl (expected .json, .gltf, .glb, .obj)"), not a JSON parse error.
// `sha256` (may be null) receives the digest of the scene file's bytes, for provenance.
Result<Scene> load_scene_with_flags(const std::string& path, const Args& args, bool quiet,
                                    std::string* sha256 = nullptr);

// The modes a comma-separated LIST names ("flat,phong"), for --shadings (sweep, motion); a usage
// error names `flag` and the item it does not know.
Result<std::vector<Shading>> parse_shading_list(const std::string& flag, const std::string& list);

// `a` followed by `b`.
std::vector<OptionSpec> concat(std::vector<OptionSpec> a, const std::vector<OptionSpec>& b);

} // namespace glint::cli
