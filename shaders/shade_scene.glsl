// The scene's lights summed for one point: bindings, specialization constants and the loops.
// Stage files include this after lighting.glsl. Light counts are specialization constants, so a
// variant's loops have fixed trip counts and a scene pays only for the light types it has:
// lights are stored directional first, then point (including area samples), then spot.
#ifndef GLINT_SHADE_SCENE_GLSL
#define GLINT_SHADE_SCENE_GLSL

#include "lighting.glsl"

layout(constant_id = GLINT_SC_DIRECTIONAL_COUNT) const uint DIRECTIONAL_COUNT = 0u;
layout(constant_id = GLINT_SC_POINT_COUNT) const uint POINT_COUNT = 0u;
layout(constant_id = GLINT_SC_SPOT_COUNT) const uint SPOT_COUNT = 0u;
layout(constant_id = GLINT_SC_BLINN) const bool BLINN = false;
layout(constant_id = GLINT_SC_INFINITE_VIEWER) const bool INFINITE_VIEWER = false;
layout(constant_id = GLINT_SC_TWO_SIDED) const bool TWO_SIDED = false;
layout(constant_id = GLINT_SC_SPECULAR) const bool SPECULAR = true;
layout(constant_id = GLINT_SC_CLAMP_VERTEX) const bool CLAMP_VERTEX = false;

layout(set = 0, binding = GLINT_BINDING_LIGHTS, std430) readonly buffer Lights { GlintLight glint_lights[]; };
layout(set = 0, binding = GLINT_BINDING_MATERIALS, std430) readonly buffer Materials { GlintMaterial glint_materials[]; };
layout(push_constant, std430) uniform Frame { GlintFrame frame; };

// Material of a vertex: the object's material with ka and kd tinted by the vertex colour.
GlintMaterial glint_material(uint index, vec3 tint) {
    GlintMaterial m = glint_materials[index];
    m.ka.rgb *= tint;
    m.kd.rgb *= tint;
    return m;
}

// I = Ke + Ka*Ia_global + sum over the scene's lights, unclamped.
vec3 glint_shade(GlintMaterial m, vec3 P, vec3 N) {
    vec3 V = glint_view_vector(P, N, frame.eye.xyz, frame.view_dir.xyz, INFINITE_VIEWER);
    vec3 c = glint_base(m, frame.global_ambient.rgb);
    uint i = 0u;
    for (uint k = 0u; k < DIRECTIONAL_COUNT; ++k, ++i)
        c += glint_light(glint_lights[i], GLINT_LIGHT_DIRECTIONAL, m, P, N, V, BLINN, SPECULAR);
    for (uint k = 0u; k < POINT_COUNT; ++k, ++i)
        c += glint_light(glint_lights[i], GLINT_LIGHT_POINT, m, P, N, V, BLINN, SPECULAR);
    for (uint k = 0u; k < SPOT_COUNT; ++k, ++i)
        c += glint_light(glint_lights[i], GLINT_LIGHT_SPOT, m, P, N, V, BLINN, SPECULAR);
    return c;
}

// Per-vertex colour as stored for interpolation (GL clamps here; glint by default does not).
vec3 glint_vertex_color(vec3 c) {
    return CLAMP_VERTEX ? clamp(c, 0.0, 1.0) : c;
}

// N with zero length (opposite normals interpolated, bad input) falls back to `fallback`.
vec3 glint_safe_normalize(vec3 n, vec3 fallback) {
    float l = length(n);
    return l > 1e-20 ? n / l : fallback;
}

#endif
