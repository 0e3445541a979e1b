// Vertex inputs of the indexed mesh stream (Gouraud and Phong): locations as in
// engine/render/gpu_types.h's gpu::Vertex, and gpu::VertexUv at location 6 (second binding).
#ifndef GLINT_MESH_VERTEX_GLSL
#define GLINT_MESH_VERTEX_GLSL

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec3 in_tint;
layout(location = 3) in uint in_material;
layout(location = 6) in vec4 in_uv; // TEXCOORD_0 in xy, TEXCOORD_1 in zw (SURFACE variants)

#endif
