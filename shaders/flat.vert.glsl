#version 460
#extension GL_GOOGLE_include_directive : require
// Flat shading: one colour per polygon, evaluated once. The polygon's vertices carry its lighting
// point and normal (centroid and face normal, or with the provoking convention the GL provoking
// vertex's position and normal); only the vertex marked `lit`, the provoking (first) vertex of
// every triangle of the polygon, evaluates the model, and the `flat` outputs hand that one
// evaluation to all of the polygon's fragments. The other vertices' outputs are never read.
// SURFACE variants split the colour into the parts a texel multiplies (glint_lit_part/_spec_part); the
// texture coordinates are interpolated, so a textured polygon is lit once and textured per pixel.
#include "shade_scene.glsl"


layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;   // the polygon's lighting normal
layout(location = 2) in vec3 in_tint;
layout(location = 3) in uint in_material;
layout(location = 4) in vec3 in_light_point; // where the polygon is lit
layout(location = 5) in uint in_lit;         // 1 on the polygon's provoking vertex
layout(location = 6) in vec4 in_uv;          // TEXCOORD_0 in xy, TEXCOORD_1 in zw (SURFACE variants)

layout(location = 0) flat out vec3 out_front;
layout(location = 1) flat out vec3 out_back;
layout(location = 2) flat out vec3 out_spec_front;
layout(location = 3) flat out vec3 out_spec_back;
layout(location = 4) flat out uint out_material;
layout(location = 5) out vec4 out_uv;        // transformed: base in xy, emissive in zw
layout(location = 6) flat out vec4 out_flags; // GlintSurface.flags

void main() {
    out_front = vec3(0.0);
    out_back = vec3(0.0);
    if (SURFACE) {
        out_spec_front = vec3(0.0);
        out_spec_back = vec3(0.0);
        out_material = in_material;
        out_uv = glint_surface_uvs(in_material, in_uv);
        out_flags = glint_surfaces[in_material].flags;
    }
    if (in_lit != 0u) {
        GlintMaterial m = glint_material(in_material, in_tint);
        if (SURFACE) {
            bool two_sided = glint_surface_two_sided(glint_surfaces[in_material].flags.z);
            GlintMaterial lit = glint_lit_part(m), spec = glint_spec_part(m);
            out_front = glint_shade(lit, in_light_point, in_normal);
            out_spec_front = glint_shade(spec, in_light_point, in_normal);
            out_back = two_sided ? glint_shade(lit, in_light_point, -in_normal) : out_front;
            out_spec_back = two_sided ? glint_shade(spec, in_light_point, -in_normal) : out_spec_front;
        } else {
            out_front = glint_shade(m, in_light_point, in_normal);
            out_back = TWO_SIDED ? glint_shade(m, in_light_point, -in_normal) : out_front;
        }
    }
    gl_Position = frame.view_proj * vec4(in_position, 1.0);
}
