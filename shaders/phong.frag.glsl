#version 460
#extension GL_GOOGLE_include_directive : require
#include "shade_scene.glsl"
#include "output_transform.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec3 in_tint;
layout(location = 3) flat in vec4 in_ka;
layout(location = 4) flat in vec4 in_kd;
layout(location = 5) flat in vec4 in_ks;
layout(location = 6) flat in vec4 in_ke;
layout(location = 7) flat in vec4 in_flags;
layout(location = 8) in vec4 in_uv;
layout(location = 0) out vec4 out_color;

void main() {
    // Interpolated normals are renormalized; one that cancels out falls back to the triangle's
    // geometric normal (oriented to the front side).
    vec3 geometric = normalize(cross(dFdx(in_position), dFdy(in_position)));
    vec3 n = glint_safe_normalize(in_normal, gl_FrontFacing ? geometric : -geometric);
    GlintMaterial m = GlintMaterial(in_ka, in_kd, in_ks, in_ke);
    bool two_sided = TWO_SIDED;
    if (SURFACE) {
        // The texels multiply ka and kd (base colour) and ke (emissive); see shade_scene.glsl.
        GlintSurfaceSample s = glint_surface_sample(in_uv, in_flags);
        if (glint_surface_discards(s, gl_FrontFacing)) discard;
        two_sided = glint_surface_two_sided(s.sides);
        m.ka.rgb *= s.base.rgb;
        m.kd.rgb *= s.base.rgb;
        m.ke.rgb *= s.emissive;
    }
    if (two_sided && !gl_FrontFacing) n = -n;
    if (TINTED) {
        m.ka.rgb *= in_tint;
        m.kd.rgb *= in_tint;
    }
    vec3 c = glint_shade(m, in_position, n);
    out_color = vec4(glint_output_color(c), 1.0);
}
