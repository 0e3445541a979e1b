# SPIR-V for every pipeline variant's stages, compiled at build time and embedded (see
# cmake/GlintShaders.cmake). Headers listed in INCLUDES rebuild every shader when they change.
glint_add_shaders(TARGET glint_shaders
  SOURCES
    flat.vert.glsl flat.frag.glsl
    gouraud.vert.glsl gouraud.frag.glsl
    phong.vert.glsl phong.frag.glsl
    shadow.vert.glsl
    lighting_test.comp.glsl tone_map_test.comp.glsl
  INCLUDES
    ${CMAKE_CURRENT_SOURCE_DIR}/glint_shared.h
    ${CMAKE_CURRENT_SOURCE_DIR}/lighting.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/shadow.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/tone_map.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/output_transform.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/shade_scene.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/mesh_vertex.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/surface_color.glsl)
