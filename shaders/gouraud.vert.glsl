#version 460
#extension GL_GOOGLE_include_directive : require
// Gouraud shading: the model evaluated at each vertex with its vertex normal; colours are
// interpolated across the polygon. With two-sided lighting the back colour uses -N (as GL does).
#include "shade_scene.glsl"

#include "mesh_vertex.glsl"

layout(location = 0) out vec3 out_front;
layout(location = 1) out vec3 out_back;

void main() {
    GlintMaterial m = glint_material(in_material, in_tint);
    vec3 n = glint_safe_normalize(in_normal, vec3(0.0, 1.0, 0.0));
    out_front = glint_vertex_color(glint_shade(m, in_position, n));
    out_back = TWO_SIDED ? glint_vertex_color(glint_shade(m, in_position, -n)) : out_front;
    gl_Position = frame.view_proj * vec4(in_position, 1.0);
}
