// glint's lighting model: the classic local illumination model of OpenGL's fixed-function
// pipeline, as one self-contained GLSL include. Another engine can include this file as is
// (with glint_shared.h beside it); it declares no bindings.
//
// Per light, with L toward the light, V toward the eye, N the unit normal, R = reflect(-L, N):
//   I_l = f_att * spot * (Ka*Ia + Kd*Id*max(N.L, 0) + Ks*Is*max(R.V, 0)^n)
// and the total is I = Ke + Ka*Ia_global + sum_l I_l (clamped to [0,1] when stored).
// f_att = 1/(a + bD + cD^2) for positional lights (times the glTF range window when range > 0),
// 1 for directional ones. Specular only where N.L > 0; n = 0 gives specular weight 1 there (never
// pow(0,0)); pow never sees a negative base. Blinn's variant uses max(N.H, 0)^n, H = |L+V|.
//
// The C++ twin is engine/model/lighting.cpp; tests/lighting_gpu_test.cpp holds the two together.
#ifndef GLINT_LIGHTING_GLSL
#define GLINT_LIGHTING_GLSL

#include "glint_shared.h"

// x^n for the specular and spot terms: x >= 0 by construction; n == 0 -> 1 (GL's convention).
float glint_pow(float x, float n) {
    return n == 0.0 ? 1.0 : pow(max(x, 0.0), n);
}

// Angular factor of a spot light; cd = dot(-L, S), the cosine between the axis and the point.
// smooth_spot says which form the light has (GlintLight.spot.w == GLINT_SPOT_SMOOTH).
float glint_spot_factor_form(GlintLight light, float cd, bool smooth_spot) {
    if (smooth_spot) {
        float t = clamp(cd * light.spot.z + light.spot2.x, 0.0, 1.0);
        return t * t;
    }
    if (light.spot.x < -1.5) return 1.0; // cutoff 180: no cone
    return cd >= light.spot.x ? glint_pow(cd, light.spot.y) : 0.0;
}

float glint_spot_factor(GlintLight light, float cd) {
    return glint_spot_factor_form(light, cd, light.spot.w == GLINT_SPOT_SMOOTH);
}

// Contribution I_l of one light whose form the caller knows: has_range must equal
// (light.attenuation.w > 0) and smooth_spot (light.spot.w == GLINT_SPOT_SMOOTH). A caller that
// knows them at compile time (glint's own shaders, through specialisation constants) lets the
// compiler drop the branches the light never takes; the result is glint_light()'s, bit for bit.
// `visibility` (shadows: 1 lit, 0 in shadow; shadow.glsl) scales the diffuse and specular terms,
// not the light's ambient one.
vec3 glint_light_form_visible(GlintLight light, uint kind, bool has_range, bool smooth_spot, GlintMaterial m, vec3 P,
                              vec3 N, vec3 V, bool blinn, bool specular, float visibility) {
    vec3 L;
    float scale = 1.0; // f_att * spot
    if (kind == GLINT_LIGHT_DIRECTIONAL) {
        L = -light.direction.xyz;
    } else {
        vec3 d = light.position.xyz - P;
        float D = length(d);
        L = D > GLINT_MIN_LIGHT_DISTANCE ? d / D : N;
        float Dc = max(D, GLINT_MIN_LIGHT_DISTANCE);
        vec4 att = light.attenuation;
        scale = 1.0 / (att.x + att.y * Dc + att.z * Dc * Dc);
        if (has_range) {
            float r = Dc / att.w;
            float w = clamp(1.0 - r * r * r * r, 0.0, 1.0);
            scale *= w * w;
        }
        if (kind == GLINT_LIGHT_SPOT) scale *= glint_spot_factor_form(light, dot(-L, light.direction.xyz), smooth_spot);
    }
    float ndl = dot(N, L);
    vec3 c = m.ka.rgb * light.ambient.rgb + visibility * (m.kd.rgb * light.diffuse.rgb * max(ndl, 0.0));
    if (specular && ndl > 0.0) {
        float s;
        if (blinn) {
            vec3 h = L + V;
            float hl = length(h);
            s = hl > 0.0 ? dot(N, h) / hl : 0.0;
        } else {
            s = dot(reflect(-L, N), V);
        }
        c += visibility * (m.ks.rgb * light.specular.rgb * glint_pow(s, m.ke.a));
    }
    return scale * c;
}

vec3 glint_light_form(GlintLight light, uint kind, bool has_range, bool smooth_spot, GlintMaterial m, vec3 P,
                      vec3 N, vec3 V, bool blinn, bool specular) {
    return glint_light_form_visible(light, kind, has_range, smooth_spot, m, P, N, V, blinn, specular, 1.0);
}

// Unit L from P toward the light, as glint_light_form computes it.
vec3 glint_light_vector(GlintLight light, uint kind, vec3 P, vec3 N) {
    if (kind == GLINT_LIGHT_DIRECTIONAL) return -light.direction.xyz;
    vec3 d = light.position.xyz - P;
    float D = length(d);
    return D > GLINT_MIN_LIGHT_DISTANCE ? d / D : N;
}

// Contribution I_l of one light. kind is GLINT_LIGHT_*; blinn picks (N.H)^n; specular = false
// drops the specular term.
vec3 glint_light(GlintLight light, uint kind, GlintMaterial m, vec3 P, vec3 N, vec3 V, bool blinn, bool specular) {
    return glint_light_form(light, kind, light.attenuation.w > 0.0, light.spot.w == GLINT_SPOT_SMOOTH, m, P, N, V,
                            blinn, specular);
}

// The light-independent part: Ke + Ka * Ia_global.
vec3 glint_base(GlintMaterial m, vec3 global_ambient) {
    return m.ke.rgb + m.ka.rgb * global_ambient;
}

// V for a point: toward the eye (local viewer) or the fixed eye-space +Z (infinite viewer). A
// point at the eye itself looks along its normal.
vec3 glint_view_vector(vec3 P, vec3 N, vec3 eye, vec3 view_dir, bool infinite_viewer) {
    if (infinite_viewer) return view_dir;
    vec3 v = eye - P;
    float l = length(v);
    return l > 0.0 ? v / l : N;
}

#endif
