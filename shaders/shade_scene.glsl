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
#include "shadow.glsl"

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
layout(constant_id = GLINT_SC_SURFACE) const bool SURFACE = false;
layout(constant_id = GLINT_SC_SHADOW_FILTER) const uint SHADOW_FILTER = GLINT_SHADOW_OFF;
layout(constant_id = GLINT_SC_SHADOW_MASK) const uint SHADOW_MASK = 0u;

layout(set = 0, binding = GLINT_BINDING_LIGHTS, std430) readonly buffer Lights { GlintLight glint_lights[]; };
layout(set = 0, binding = GLINT_BINDING_LIGHTS_UNIFORM, std140) uniform LightsUniform {
    GlintLight glint_uniform_lights[LIGHT_CAPACITY];
};
layout(set = 0, binding = GLINT_BINDING_MATERIALS, std430) readonly buffer Materials { GlintMaterial glint_materials[]; };
layout(set = 0, binding = GLINT_BINDING_SURFACES, std430) readonly buffer Surfaces { GlintSurface glint_surfaces[]; };
layout(set = GLINT_SET_TEXTURES, binding = GLINT_BINDING_BASE_TEXTURE) uniform sampler2D glint_base_texture;
layout(set = GLINT_SET_TEXTURES, binding = GLINT_BINDING_EMISSIVE_TEXTURE) uniform sampler2D glint_emissive_texture;
layout(set = 0, binding = GLINT_BINDING_SHADOW_MAPS) uniform sampler2DArray glint_shadow_maps;
layout(set = 0, binding = GLINT_BINDING_SHADOW_LAYERS, std430) readonly buffer ShadowLayers {
    GlintShadowLayer glint_shadow_layers[];
};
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
    float visibility = 1.0;
    if (SHADOW_FILTER != GLINT_SHADOW_OFF && (masked ? (SHADOW_MASK & bit) != 0u : l.spot2.y >= 0.0)) {
        // Only where the light faces the point (elsewhere it adds its ambient term alone) and
        // reaches it: inside a spot's cone and a range window; elsewhere it adds nothing at all.
        // (llvmpipe skips a branch that no lane of a fragment group takes.)
        vec3 L = glint_light_vector(l, kind, P, N);
        bool reaches = dot(N, L) > 0.0;
        if (kind == GLINT_LIGHT_SPOT) reaches = reaches && glint_spot_factor_form(l, dot(-L, l.direction.xyz), smooth_spot) > 0.0;
        if (has_range) reaches = reaches && length(l.position.xyz - P) < l.attenuation.w;
        if (reaches) {
            uint layer = glint_shadow_layer(uint(l.spot2.y), uint(l.spot2.z), P,
                                            glint_shadow_layers[uint(l.spot2.y)].eye.xyz);
            visibility = glint_shadow_visibility(glint_shadow_maps, glint_shadow_layers[layer], layer, P, N, L,
                                                 frame.shadow, SHADOW_FILTER);
        }
    }
    return glint_light_form_visible(l, kind, has_range, smooth_spot, m, P, N, V, BLINN, SPECULAR, visibility);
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

// ---- Surface inputs (SURFACE variants only) --------------------------------------------------
// The vertex stage reads the material's GlintSurface and hands the fragment stage its two
// transformed texture coordinates and its flags: KHR_texture_transform is affine, so transforming
// per vertex and interpolating equals transforming the interpolated coordinate. (A fragment-stage
// read would not do: on llvmpipe a storage-buffer load gives 0 in a quad's helper lanes, so the
// texture coordinate derivatives, and with them the mip level, would be wrong along every edge.)
vec2 glint_surface_uv(vec4 row_u, vec4 row_v, vec4 uv) {
    vec2 st = row_v.w > 0.5 ? uv.zw : uv.xy;
    return vec2(dot(row_u.xyz, vec3(st, 1.0)), dot(row_v.xyz, vec3(st, 1.0)));
}

// Vertex stage: xy = the base-colour texture's coordinate, zw = the emissive texture's.
vec4 glint_surface_uvs(uint material, vec4 uv) {
    GlintSurface s = glint_surfaces[material];
    return vec4(glint_surface_uv(s.base_u, s.base_v, uv), glint_surface_uv(s.emissive_u, s.emissive_v, uv));
}

// Fragment stage: the material's textures sampled at the fragment: the texels that multiply ka
// and kd (base) and ke (emissive), and the alpha a mask compares with the cutoff. Both textures
// are always sampled (a white texel is bound when a material has none), so the implicit-LOD
// lookups stay in uniform control flow; a draw draws one material, so its textures are the draw's
// bindings. `flags` is GlintSurface.flags.
struct GlintSurfaceSample {
    vec4 base;     // rgb multiplies ka and kd; a = alpha factor x texel alpha
    vec3 emissive; // multiplies ke
    float cutoff;  // < 0: no mask
    float sides;   // GLINT_SIDES_*
};

GlintSurfaceSample glint_surface_sample(vec4 uvs, vec4 flags) {
    GlintSurfaceSample r;
    r.base = texture(glint_base_texture, uvs.xy);
    r.emissive = texture(glint_emissive_texture, uvs.zw).rgb;
    r.base.a *= flags.x;
    r.cutoff = flags.y;
    r.sides = flags.z;
    return r;
}

// Whether a fragment is dropped: under the alpha cutoff (MASK), or a back face of a material that
// culls them (glTF doubleSided = false; render.two_sided overrides).
bool glint_surface_discards(GlintSurfaceSample s, bool front_facing) {
    if (s.base.a < s.cutoff) return true;
    return !TWO_SIDED && !front_facing && s.sides == GLINT_SIDES_CULL;
}

// The vertex-lit modes (flat, Gouraud) of SURFACE variants light the material in two parts, since
// the texel is known only per fragment. The model is linear in the material, so with `lit` (ka
// and kd terms: no specular, no emission) and `spec` (specular only), lit * texel + spec +
// ke * emissive texel is the lecture's model with ka and kd multiplied by the texel (GL's
// modulate with a separate specular colour); surface_color.glsl puts them together.
GlintMaterial glint_lit_part(GlintMaterial m) {
    m.ks = vec4(0.0);
    m.ke.rgb = vec3(0.0);
    return m;
}
GlintMaterial glint_spec_part(GlintMaterial m) {
    m.ka = vec4(0.0);
    m.kd = vec4(0.0);
    m.ke.rgb = vec3(0.0);
    return m;
}

// Whether a back face is lit with the flipped normal: the scene's two_sided, or the material's.
bool glint_surface_two_sided(float sides) {
    return TWO_SIDED || sides == GLINT_SIDES_TWO_SIDED;
}

#endif
