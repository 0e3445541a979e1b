// The peer's per-pixel mode: the lecture's model as an OpenGL 2 program writes it, a GLSL 1.20
// vertex + fragment shader pair evaluating the same equation as glint's Phong variant (the same
// specular model, viewer, attenuation, GL spot, two-sided rule), per fragment.
//
// It is set up as a GL user who cares about speed would set it up: the light count and each
// light's kind are baked into the source (one program per scene, as engines build shader
// permutations), so there is no per-light branch on the kind; the products of material and light
// colours (GL's gl_FrontLightProduct) are computed once per material on the CPU; light data are
// plain uniforms. Any number of lights is one pass (uniform arrays, not gl_LightSource[8]).
#pragma once

#include "model/punctual.h"

#include <glint/scene.h>

#include <cstdio>
#include <string>
#include <vector>

namespace bench {

inline std::string gl2_vertex_source() {
    return R"(#version 120
varying vec3 v_position; // world space (the scene's meshes are in world space: model = identity)
varying vec3 v_normal;
void main() {
    v_position = gl_Vertex.xyz;
    v_normal = gl_Normal;
    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
)";
}

// Fragment shader for these lights and settings. Uniforms: u_eye, u_view_dir, u_scene_color
// (Ke + Ka * global ambient), u_shininess, and per light i: u_pos[i] (position or direction the
// light travels), u_att[i] (a, b, c), u_spot[i] (axis xyz, cos cutoff w; smooth spots: scale and
// offset in u_smooth[i]), u_spot_exp[i], u_range[i], u_amb[i], u_dif[i], u_spec[i] (material x
// light products). glTF lights (KHR_lights_punctual: range window, smooth cone) are written as a
// glTF viewer's GLSL writes them.
inline std::string gl2_fragment_source(const std::vector<glint::PunctualLight>& lights,
                                       const glint::RenderSettings& r) {
    bool blinn = r.specular == glint::SpecularModel::blinn;
    bool local = r.viewer == glint::Viewer::local;
    std::string n = std::to_string(std::max<size_t>(lights.size(), 1));
    std::string s = "#version 120\nvarying vec3 v_position;\nvarying vec3 v_normal;\n"
                    "uniform vec3 u_eye, u_view_dir, u_scene_color;\nuniform float u_shininess;\n"
                    "uniform vec3 u_pos[" +
                    n + "], u_att[" + n + "], u_amb[" + n + "], u_dif[" + n + "], u_spec[" + n +
                    "];\nuniform vec4 u_spot[" + n + "];\nuniform vec2 u_smooth[" + n +
                    "];\nuniform float u_spot_exp[" + n + "], u_range[" + n +
                    "];\n"
                    "vec3 light(int i, vec3 L, float att, vec3 N, vec3 V) {\n"
                    "    float ndl = dot(N, L);\n"
                    "    vec3 c = u_amb[i] + u_dif[i] * max(ndl, 0.0);\n"
                    "    if (ndl > 0.0) {\n";
    s += blinn ? "        float sp = max(dot(N, normalize(L + V)), 0.0);\n"
               : "        float sp = max(dot(reflect(-L, N), V), 0.0);\n";
    s += "        c += u_spec[i] * (u_shininess == 0.0 ? 1.0 : pow(sp, u_shininess));\n"
         "    }\n"
         "    return att * c;\n"
         "}\n"
         "void main() {\n"
         "    vec3 N = normalize(v_normal);\n";
    if (r.two_sided) s += "    if (!gl_FrontFacing) N = -N;\n";
    s += local ? "    vec3 V = normalize(u_eye - v_position);\n" : "    vec3 V = u_view_dir;\n";
    s += "    vec3 c = u_scene_color;\n    vec3 d; float D; vec3 L; float att;\n";
    for (size_t i = 0; i < lights.size(); ++i) {
        const glint::PunctualLight& l = lights[i];
        std::string k = std::to_string(i);
        if (l.kind == glint::PunctualKind::directional) {
            s += "    c += light(" + k + ", -u_pos[" + k + "], 1.0, N, V);\n";
            continue;
        }
        s += "    d = u_pos[" + k +
             "] - v_position; D = length(d); L = d / D;\n"
             "    att = 1.0 / (u_att[" +
             k + "].x + u_att[" + k + "].y * D + u_att[" + k + "].z * D * D);\n";
        if (l.range > 0)
            s += "    { float r = D / u_range[" + k +
                 "]; float w = clamp(1.0 - r * r * r * r, 0.0, 1.0); att *= w * w; }\n";
        if (l.kind == glint::PunctualKind::spot && l.spot_form == glint::SpotForm::smooth) {
            s += "    { float t = clamp(dot(-L, u_spot[" + k + "].xyz) * u_smooth[" + k + "].x + u_smooth[" + k +
                 "].y, 0.0, 1.0); att *= t * t; }\n";
        } else if (l.kind == glint::PunctualKind::spot) {
            s += "    { float cd = dot(-L, u_spot[" + k + "].xyz); att *= cd >= u_spot[" + k +
                 "].w ? pow(max(cd, 0.0), u_spot_exp[" + k + "]) : 0.0; }\n";
        }
        s += "    c += light(" + k + ", L, att, N, V);\n";
    }
    s += "    gl_FragColor = vec4(clamp(c, 0.0, 1.0), 1.0);\n}\n";
    return s;
}

} // namespace bench
