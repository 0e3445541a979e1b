#version 460
// Another engine's fragment shader using glint's lighting model and tone map from GLINT_SHADER_DIR:
// its own bindings, glint's structs and functions.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"
#include "tone_map.glsl"

layout(std140, set = 0, binding = 0) uniform Scene {
    GlintLight light;
    GlintMaterial material;
    GlintFrame frame;
};
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 0) out vec4 out_color;

void main() {
    vec3 N = normalize(in_normal);
    vec3 V = glint_view_vector(in_position, N, frame.eye.xyz, frame.view_dir.xyz, false);
    vec3 c = glint_base(material, frame.global_ambient.xyz) +
             glint_light(light, GLINT_LIGHT_POINT, material, in_position, N, V, false, true);
    out_color = vec4(glint_tone_map(c, GLINT_TONE_MAP_KHR_PBR_NEUTRAL), 1.0);
}
