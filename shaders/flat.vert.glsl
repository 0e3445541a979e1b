#version 460
#extension GL_GOOGLE_include_directive : require
// Flat shading: one colour per polygon. Every vertex of a polygon carries the same lighting point
// and normal (the polygon's centroid and face normal, or with the provoking convention the GL
// provoking vertex's position and normal), so the colour is the same on all of them and the
// `flat` output hands the fragment stage exactly one evaluation per polygon.
#include "shade_scene.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;   // the polygon's lighting normal
layout(location = 2) in vec3 in_tint;
layout(location = 3) in uint in_material;
layout(location = 4) in vec3 in_light_point; // where the polygon is lit

layout(location = 0) flat out vec3 out_front;
layout(location = 1) flat out vec3 out_back;

void main() {
    GlintMaterial m = glint_material(in_material, in_tint);
    out_front = glint_shade(m, in_light_point, in_normal);
    out_back = TWO_SIDED ? glint_shade(m, in_light_point, -in_normal) : out_front;
    gl_Position = frame.view_proj * vec4(in_position, 1.0);
}
