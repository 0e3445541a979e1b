// The scene's lights summed for one point: bindings, specialization constants and the loops.
// Stage files include this after lighting.glsl. Light counts are specialization constants, so a
// variant's loops have fixed trip counts and a scene pays only for the light types it has:
// lights are stored directional first, then point (including area samples), then spot.
//
// Why the loops are unrolled ([[unroll]]; the trip counts are specialization constants): on
// llvmpipe a light read at a constant offset of a uniform buffer is one scalar load, while a read
// at a loop-dependent offset is a gather, and a storage buffer read is a loop over the SIMD lanes
// with a bounds check each. Unrolled, every light's offset, kind and form (range window, smooth
// spot: the masks below, for the first GLINT_SC_MASKED_LIGHTS lights) are constants, and the
// branches a light does not take are gone before code generation. (Unrolling by hand in the
// source cost 10x the pipeline creation time for the same frames.)
#ifndef GLINT_SHADE_SCENE_GLSL
#define GLINT_SHADE_SCENE_GLSL

#extension GL_EXT_control_flow_attributes : require

#include "lighting.glsl"

layout(constant_id = GLINT_SC_DIRECTIONAL_COUNT) const uint DIRECTIONAL_COUNT = 0u;
layout(constant_id = GLINT_SC_POINT_COUNT) const uint POINT_COUNT = 0u;
layout(constant_id = GLINT_SC_SPOT_COUNT) const uint SPOT_COUNT = 0u;
layout(constant_id = GLINT_SC_BLINN) const bool BLINN = false;
layout(constant_id = GLINT_SC_INFINITE_VIEWER) const bool INFINITE_VIEWER = false;
layout(constant_id = GLINT_SC_TWO_SIDED) const bool TWO_SIDED = false;
layout(constant_id = GLINT_SC_SPECULAR) const bool SPECULAR = true;
layout(constant_id = GLINT_SC_CLAMP_VERTEX) const bool CLAMP_VERTEX = false;
layout(constant_id = GLINT_SC_LIGHTS_IN_UNIFORM) const bool LIGHTS_IN_UNIFORM = false;
layout(constant_id = GLINT_SC_LIGHT_CAPACITY) const uint LIGHT_CAPACITY = 1u;
layout(constant_id = GLINT_SC_RANGE_MASK) const uint RANGE_MASK = 0u;
layout(constant_id = GLINT_SC_SMOOTH_MASK) const uint SMOOTH_MASK = 0u;
layout(constant_id = GLINT_SC_TINTED) const bool TINTED = true;

layout(set = 0, binding = GLINT_BINDING_LIGHTS, std430) readonly buffer Lights { GlintLight glint_lights[]; };
layout(set = 0, binding = GLINT_BINDING_LIGHTS_UNIFORM, std140) uniform LightsUniform {
    GlintLight glint_uniform_lights[LIGHT_CAPACITY];
};
layout(set = 0, binding = GLINT_BINDING_MATERIALS, std430) readonly buffer Materials { GlintMaterial glint_materials[]; };
layout(push_constant, std430) uniform Frame { GlintFrame frame; };

const uint GLINT_LIGHT_COUNT = DIRECTIONAL_COUNT + POINT_COUNT + SPOT_COUNT;

// Material of a vertex: the object's material with ka and kd tinted by the vertex colour.
GlintMaterial glint_material(uint index, vec3 tint) {
    GlintMaterial m = glint_materials[index];
    if (TINTED) {
        m.ka.rgb *= tint;
        m.kd.rgb *= tint;
    }
    return m;
}

GlintLight glint_light_at(uint i) {
    if (LIGHTS_IN_UNIFORM) return glint_uniform_lights[i];
    return glint_lights[i];
}

// Light i's contribution, kind given by where it is stored; its form comes from the masks for
// the first lights and from its own data after them.
vec3 glint_scene_light(uint i, uint kind, GlintMaterial m, vec3 P, vec3 N, vec3 V) {
    GlintLight l = glint_light_at(i);
    bool masked = i < GLINT_SC_MASKED_LIGHTS;
    uint bit = 1u << (i & 31u);
    bool has_range = masked ? (RANGE_MASK & bit) != 0u : l.attenuation.w > 0.0;
    bool smooth_spot = masked ? (SMOOTH_MASK & bit) != 0u : l.spot.w == GLINT_SPOT_SMOOTH;
    return glint_light_form(l, kind, has_range, smooth_spot, m, P, N, V, BLINN, SPECULAR);
}

// I = Ke + Ka*Ia_global + sum over the scene's lights in stored order, unclamped. One loop per
// kind, so that the kind is a constant in each; [[unroll]] asks the driver to unroll them (their
// trip counts are specialization constants), which makes every light's offset and form constant.
vec3 glint_shade(GlintMaterial m, vec3 P, vec3 N) {
    vec3 V = glint_view_vector(P, N, frame.eye.xyz, frame.view_dir.xyz, INFINITE_VIEWER);
    vec3 c = glint_base(m, frame.global_ambient.rgb);
    [[unroll]] for (uint i = 0u; i < DIRECTIONAL_COUNT; ++i)
        c += glint_scene_light(i, GLINT_LIGHT_DIRECTIONAL, m, P, N, V);
    [[unroll]] for (uint i = DIRECTIONAL_COUNT; i < DIRECTIONAL_COUNT + POINT_COUNT; ++i)
        c += glint_scene_light(i, GLINT_LIGHT_POINT, m, P, N, V);
    [[unroll]] for (uint i = DIRECTIONAL_COUNT + POINT_COUNT; i < GLINT_LIGHT_COUNT; ++i)
        c += glint_scene_light(i, GLINT_LIGHT_SPOT, m, P, N, V);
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
