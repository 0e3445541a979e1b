#version 460
// The shadow pass: every triangle of the world drawn into one layer of the shadow-map array,
// depth only (no fragment stage). The layer's world -> clip matrix is the push constant.
layout(location = 0) in vec3 in_position;
layout(push_constant, std430) uniform Layer { mat4 view_proj; } layer;

void main() {
    gl_Position = layer.view_proj * vec4(in_position, 1.0);
}
