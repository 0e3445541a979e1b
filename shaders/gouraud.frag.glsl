#version 460
#extension GL_GOOGLE_include_directive : require
#include "shade_scene.glsl"
#include "output_transform.glsl"

layout(location = 0) in vec3 in_front;
layout(location = 1) in vec3 in_back;
layout(location = 0) out vec4 out_color;

void main() {
    vec3 c = (TWO_SIDED && !gl_FrontFacing) ? in_back : in_front;
    out_color = vec4(glint_output_color(c), 1.0);
}
