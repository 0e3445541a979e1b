#version 460
#extension GL_GOOGLE_include_directive : require
#include "shade_scene.glsl"
#include "output_transform.glsl"

#include "surface_color.glsl"

layout(location = 0) in vec3 in_front;
layout(location = 1) in vec3 in_back;
layout(location = 2) in vec3 in_spec_front;
layout(location = 3) in vec3 in_spec_back;
layout(location = 4) flat in uint in_material;
layout(location = 5) in vec4 in_uv;
layout(location = 6) flat in vec4 in_flags;
layout(location = 0) out vec4 out_color;

void main() {
    vec3 c = (TWO_SIDED && !gl_FrontFacing) ? in_back : in_front;
    if (SURFACE) c = glint_surface_color(in_material, in_uv, in_flags, in_front, in_back, in_spec_front, in_spec_back);
    out_color = vec4(glint_output_color(c), 1.0);
}
