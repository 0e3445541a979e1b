#version 460
#extension GL_GOOGLE_include_directive : require
// Test harness: evaluates glint_light() for one case per invocation, so tests can hold the GLSL
// model against the C++ reference (tests/lighting_gpu_test.cpp). A case whose material.ka.a is
// not 1 is a shadowed one: glint_light_form_visible() with that visibility.
#include "lighting.glsl"

layout(local_size_x = 64) in;

struct Case {
    GlintLight light;
    GlintMaterial material;
    vec4 position; // xyz P; w = light kind
    vec4 normal;   // xyz N; w = 1: blinn
    vec4 view;     // xyz eye position (local viewer) or view direction (infinite viewer);
                   // w: bit 0 specular on, bit 1 infinite viewer
};

layout(set = 0, binding = 0, std430) readonly buffer Cases { Case cases[]; };
layout(set = 0, binding = 1, std430) writeonly buffer Results { vec4 results[]; };
layout(push_constant) uniform Count { uint count; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= count) return;
    Case c = cases[i];
    uint flags = uint(c.view.w);
    bool infinite_viewer = (flags & 2u) != 0u;
    vec3 V = glint_view_vector(c.position.xyz, c.normal.xyz, c.view.xyz, c.view.xyz, infinite_viewer);
    float visibility = c.material.ka.a;
    vec3 r = visibility == 1.0
                 ? glint_light(c.light, uint(c.position.w), c.material, c.position.xyz, c.normal.xyz, V,
                               c.normal.w != 0.0, (flags & 1u) != 0u)
                 : glint_light_form_visible(c.light, uint(c.position.w), c.light.attenuation.w > 0.0,
                                            c.light.spot.w == GLINT_SPOT_SMOOTH, c.material, c.position.xyz,
                                            c.normal.xyz, V, c.normal.w != 0.0, (flags & 1u) != 0u, visibility);
    results[i] = vec4(r, 0.0);
}
