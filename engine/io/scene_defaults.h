// Values a scene file may leave out, per compatibility mode. The one place these numbers live:
// the loader reads them, docs/scene-format.md tabulates them, tests compare against them.
//
//                        glint (Compat::none)          GL (Compat::gl, `--compat gl`)
//   global ambient       [0.05, 0.05, 0.05]            [0.2, 0.2, 0.2]   GL_LIGHT_MODEL_AMBIENT
//   material ka          = the material's kd           [0.2, 0.2, 0.2]   GL_AMBIENT
//   material kd          [0.8, 0.8, 0.8]               [0.8, 0.8, 0.8]   GL_DIFFUSE
//   material ks, ke      [0, 0, 0]                     [0, 0, 0]         GL_SPECULAR, GL_EMISSION
//   material shininess   32                            0                 GL_SHININESS
//   render.viewer        local                         infinite          GL_LIGHT_MODEL_LOCAL_VIEWER
//   render.specular      phong                         blinn, FORCED     (GL has no (R.V)^n)
//   flat_convention      centroid                      provoking         GL_FLAT
//   clamp_vertex_colors  false                         true              GL clamps vertex colours
//
// In GL mode what the file states stays (e.g. "viewer": "local"), with one exception: `specular`
// is always blinn, because the purpose of the mode is to reproduce a fixed-function image and
// fixed-function GL cannot compute Phong's (R.V)^n.
//
// The same in both modes: lights ambient 0, diffuse 1, specular 1 (GL_LIGHT0), attenuation
// [1, 0, 0]; camera eye [0,0,5], target origin, up +Y, fov_y 45, near 0.1, far 100; image 512x512,
// background black; area-light sample counts below.
#pragma once

#include <glint/scene.h>

#include <optional>

namespace glint {

struct SceneDefaults {
    dvec3 global_ambient;
    std::optional<dvec3> material_ka; // nullopt: ka is the material's own kd
    dvec3 material_kd;
    dvec3 material_ks;
    dvec3 material_ke;
    double material_shininess;
    Viewer viewer;
    SpecularModel specular;
    bool specular_forced; // the file's `render.specular` is overridden
    FlatConvention flat_convention;
    bool clamp_vertex_colors;
};

inline SceneDefaults scene_defaults(Compat compat) {
    if (compat == Compat::gl) {
        return {dvec3(0.2), dvec3(0.2),       dvec3(0.8),           dvec3(0.0), dvec3(0.0),
                0.0,        Viewer::infinite, SpecularModel::blinn, true,       FlatConvention::provoking,
                true};
    }
    return {dvec3(0.05), std::nullopt,  dvec3(0.8),           dvec3(0.0), dvec3(0.0),
            32.0,        Viewer::local, SpecularModel::phong, false,      FlatConvention::centroid,
            false};
}

// Area-light sample counts when the file gives none: enough to read as a soft source, few enough
// that a scene with several area lights stays cheap.
inline constexpr int default_rect_samples_u = 4;
inline constexpr int default_rect_samples_v = 4;
inline constexpr int default_disk_samples = 16;
inline constexpr int default_line_samples = 8;

// Name of the material a scene gets when it defines none.
inline constexpr const char* default_material_name = "default";

// The material a scene or model gets when it defines none: the mode's material defaults, named
// default_material_name. The one definition; glint::default_material() is this in glint's mode.
inline Material default_material(const SceneDefaults& defaults) {
    Material m;
    m.name = default_material_name;
    m.kd = defaults.material_kd;
    m.ka = defaults.material_ka.value_or(m.kd);
    m.ks = defaults.material_ks;
    m.ke = defaults.material_ke;
    m.shininess = defaults.material_shininess;
    return m;
}

} // namespace glint
