// The scene's lights summed for one point: bindings, specialization constants and the loops.
// Stage files include this after lighting.glsl. Light counts are specialization constants, so a
// variant's loops have fixed trip counts and a scene pays only for the light types it has:
// lights are stored directional first, then point (including area samples), then spot.
//
// Why the first GLINT_SC_MASKED_LIGHTS lights are unrolled by hand (GLINT_SLOT below) instead of
// left to the driver's loop unroller: on llvmpipe a light read at a constant offset of a uniform
// buffer is one scalar load, while a read at a loop-dependent offset is a gather, and a storage
// buffer read is a loop over the SIMD lanes with a bounds check each. Unrolled, every light's
// offset, kind and form (range window, smooth spot) are constants, and the branches a light does
// not take are gone before code generation. Drivers that unroll well lose nothing.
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

uint glint_kind_of(uint i) {
    return i < DIRECTIONAL_COUNT ? GLINT_LIGHT_DIRECTIONAL
                                 : (i < DIRECTIONAL_COUNT + POINT_COUNT ? GLINT_LIGHT_POINT : GLINT_LIGHT_SPOT);
}

#define GLINT_SLOT(i) \
    if (i < GLINT_LIGHT_COUNT) c += glint_scene_light(i, glint_kind_of(i), m, P, N, V);

// I = Ke + Ka*Ia_global + sum over the scene's lights in stored order, unclamped.
vec3 glint_shade(GlintMaterial m, vec3 P, vec3 N) {
    vec3 V = glint_view_vector(P, N, frame.eye.xyz, frame.view_dir.xyz, INFINITE_VIEWER);
    vec3 c = glint_base(m, frame.global_ambient.rgb);
    GLINT_SLOT(0u) GLINT_SLOT(1u) GLINT_SLOT(2u) GLINT_SLOT(3u) GLINT_SLOT(4u) GLINT_SLOT(5u) GLINT_SLOT(6u)
    GLINT_SLOT(7u) GLINT_SLOT(8u) GLINT_SLOT(9u) GLINT_SLOT(10u) GLINT_SLOT(11u) GLINT_SLOT(12u) GLINT_SLOT(13u)
    GLINT_SLOT(14u) GLINT_SLOT(15u) GLINT_SLOT(16u) GLINT_SLOT(17u) GLINT_SLOT(18u) GLINT_SLOT(19u)
    GLINT_SLOT(20u) GLINT_SLOT(21u) GLINT_SLOT(22u) GLINT_SLOT(23u) GLINT_SLOT(24u) GLINT_SLOT(25u)
    GLINT_SLOT(26u) GLINT_SLOT(27u) GLINT_SLOT(28u) GLINT_SLOT(29u) GLINT_SLOT(30u) GLINT_SLOT(31u)
    // The rest, one loop per kind so that the kind stays a constant.
    for (uint i = max(GLINT_SC_MASKED_LIGHTS, 0u); i < DIRECTIONAL_COUNT; ++i)
        c += glint_scene_light(i, GLINT_LIGHT_DIRECTIONAL, m, P, N, V);
    for (uint i = max(GLINT_SC_MASKED_LIGHTS, DIRECTIONAL_COUNT); i < DIRECTIONAL_COUNT + POINT_COUNT; ++i)
        c += glint_scene_light(i, GLINT_LIGHT_POINT, m, P, N, V);
    for (uint i = max(GLINT_SC_MASKED_LIGHTS, DIRECTIONAL_COUNT + POINT_COUNT); i < GLINT_LIGHT_COUNT; ++i)
        c += glint_scene_light(i, GLINT_LIGHT_SPOT, m, P, N, V);
    return c;
}

#undef GLINT_SLOT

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
