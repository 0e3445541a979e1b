#version 460
#extension GL_GOOGLE_include_directive : require
// Phong shading: position and normal interpolated, the model evaluated per fragment.
#include "shade_scene.glsl"

#include "mesh_vertex.glsl"

layout(location = 0) out vec3 out_position;
layout(location = 1) out vec3 out_normal;
layout(location = 2) out vec3 out_tint;
layout(location = 3) flat out uint out_material;

void main() {
    out_position = in_position;
    out_normal = in_normal;
    out_tint = in_tint;
    out_material = in_material;
    gl_Position = frame.view_proj * vec4(in_position, 1.0);
}
