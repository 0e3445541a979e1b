#version 460
#extension GL_GOOGLE_include_directive : require
// Phong shading: position and normal interpolated, the model evaluated per fragment. The
// material is read here, once per vertex, and handed on flat (a material is per object, so all
// of a triangle's vertices agree): a per-fragment read from the storage buffer would cost a
// lane-by-lane load on llvmpipe. The tint is interpolated only when the scene has vertex colours.
#include "shade_scene.glsl"

#include "mesh_vertex.glsl"

layout(location = 0) out vec3 out_position;
layout(location = 1) out vec3 out_normal;
layout(location = 2) out vec3 out_tint;
layout(location = 3) flat out vec4 out_ka;
layout(location = 4) flat out vec4 out_kd;
layout(location = 5) flat out vec4 out_ks;
layout(location = 6) flat out vec4 out_ke;
layout(location = 7) flat out vec4 out_flags; // SURFACE variants: GlintSurface.flags
layout(location = 8) out vec4 out_uv;         // SURFACE variants: transformed, base xy, emissive zw

void main() {
    out_position = in_position;
    out_normal = in_normal;
    if (TINTED) out_tint = in_tint;
    if (SURFACE) {
        out_flags = glint_surfaces[in_material].flags;
        out_uv = glint_surface_uvs(in_material, in_uv);
    }
    GlintMaterial m = glint_materials[in_material];
    out_ka = m.ka;
    out_kd = m.kd;
    out_ks = m.ks;
    out_ke = m.ke;
    gl_Position = frame.view_proj * vec4(in_position, 1.0);
}
