#version 460
#extension GL_GOOGLE_include_directive : require
// Gouraud shading: the model evaluated at each vertex with its vertex normal; colours are
// interpolated across the polygon. With two-sided lighting the back colour uses -N (as GL does).
// SURFACE variants split the colour into the parts a texel multiplies (glint_lit_part/_spec_part).
#include "shade_scene.glsl"

#include "mesh_vertex.glsl"

layout(location = 0) out vec3 out_front;
layout(location = 1) out vec3 out_back;
layout(location = 2) out vec3 out_spec_front;
layout(location = 3) out vec3 out_spec_back;
layout(location = 4) flat out uint out_material;
layout(location = 5) out vec4 out_uv;        // transformed: base in xy, emissive in zw
layout(location = 6) flat out vec4 out_flags; // GlintSurface.flags

void main() {
    GlintMaterial m = glint_material(in_material, in_tint);
    vec3 n = glint_safe_normalize(in_normal, vec3(0.0, 1.0, 0.0));
    if (SURFACE) {
        bool two_sided = glint_surface_two_sided(glint_surfaces[in_material].flags.z);
        GlintMaterial lit = glint_lit_part(m), spec = glint_spec_part(m);
        out_front = glint_vertex_color(glint_shade(lit, in_position, n));
        out_spec_front = glint_vertex_color(glint_shade(spec, in_position, n));
        out_back = two_sided ? glint_vertex_color(glint_shade(lit, in_position, -n)) : out_front;
        out_spec_back = two_sided ? glint_vertex_color(glint_shade(spec, in_position, -n)) : out_spec_front;
        out_material = in_material;
        out_uv = glint_surface_uvs(in_material, in_uv);
        out_flags = glint_surfaces[in_material].flags;
    } else {
        out_front = glint_vertex_color(glint_shade(m, in_position, n));
        out_back = TWO_SIDED ? glint_vertex_color(glint_shade(m, in_position, -n)) : out_front;
    }
    gl_Position = frame.view_proj * vec4(in_position, 1.0);
}
