// Golden-image suites: the manifest `glint check SUITE.json` reads (docs/diff.md, "Suites").
//
//   {"name": "lecture",
//    "policy": {"fail": 0.0039215686, "fail_percent": 0.1, "hard_fail": 0.0156862745},
//    "cases": [{"scene": "../scenes/lecture/*.json", "shading": ["flat", "gouraud", "phong"],
//               "width": 128, "golden": "golden/golden.{scene}.{shading}.png"}]}
//
// - A case entry names a scene (or a glob, `*` and `?` in the file name only, matched in sorted
//   order), the golden (a template: {scene} is the scene file's stem, {shading} the mode, {name}
//   the case name), and optional overrides of the scene's render settings: every `glint render`
//   scene flag (shading, width/height, msaa, specular, viewer, two_sided, flat_convention,
//   gouraud_specular, srgb, area_samples, compat). A `shading` array expands the entry into one
//   case per mode. Width without height (or the reverse) keeps the scene's aspect.
// - `policy` holds `glint diff`'s thresholds by their flag names without dashes (fail,
//   fail_percent, hard_fail, allow_failures, warn, warn_percent, hard_warn). The suite's policy is
//   the default; a case's policy overrides it key by key.
// - Case names ({scene}, or {scene}.{shading} for an expanded entry, unless `name` says
//   otherwise) must be unique: they name the outputs and the report rows.
// - Paths are relative to the manifest's folder. A manifest is a project's own CI
//   configuration, so `..` is allowed; the scenes themselves are still loaded through the scene
//   loader's own checks.
// Read through io/json_reader.h with the scene loader's limits: every error names the manifest
// and the JSON path (`cases[2].shading[1]`).
#pragma once

#include "metrics/diff_policy.h"

#include <glint/result.h>
#include <glint/scene.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace glint {

// Overrides of a scene's RenderSettings (and its load-time compat), unset = as the scene says.
struct RenderOverrides {
    std::optional<Shading> shading;
    std::optional<int> width, height, msaa, area_samples;
    std::optional<SpecularModel> specular;
    std::optional<Viewer> viewer;
    std::optional<FlatConvention> flat_convention;
    std::optional<bool> two_sided, gouraud_specular, srgb;
    std::optional<Compat> compat;
};

struct SuiteCase {
    size_t index = 0;      // position in the expanded suite (the report's order)
    std::string name;      // unique
    std::string json_path; // "cases[3]", for messages
    std::filesystem::path scene;
    std::filesystem::path golden;
    RenderOverrides overrides;
    DiffPolicy policy;
};

struct Suite {
    std::string name;
    std::filesystem::path manifest;
    DiffPolicy policy; // the default
    std::vector<SuiteCase> cases;
};

Result<Suite> load_suite(const std::filesystem::path& manifest);

// Every case's scene, each file loaded once per compat mode (a scene expanded over three shading
// modes is parsed once; model meshes are shared between the copies). An error names the
// manifest, the case's JSON path and name, then the scene loader's message.
Result<std::vector<Scene>> load_case_scenes(const Suite& suite);
// Applies overrides to a loaded scene (all but compat, which applies at load time).
void apply_overrides(const RenderOverrides& overrides, Scene& scene);

} // namespace glint
