// Fragment stages only. The fragment colour of the vertex-lit modes (flat, Gouraud) in SURFACE
// variants, from the two parts the vertex stage lit (shade_scene.glsl's glint_lit_part and
// glint_spec_part): lit * base texel + spec + ke * emissive texel. Discards masked fragments and
// culled back faces.
#ifndef GLINT_SURFACE_COLOR_GLSL
#define GLINT_SURFACE_COLOR_GLSL

vec3 glint_surface_color(uint material, vec4 uvs, vec4 flags, vec3 lit_front, vec3 lit_back, vec3 spec_front,
                         vec3 spec_back) {
    GlintSurfaceSample s = glint_surface_sample(uvs, flags);
    if (glint_surface_discards(s, gl_FrontFacing)) discard;
    bool back = glint_surface_two_sided(s.sides) && !gl_FrontFacing;
    vec3 ke = glint_materials[material].ke.rgb;
    return (back ? lit_back : lit_front) * s.base.rgb + (back ? spec_back : spec_front) + ke * s.emissive;
}

#endif
