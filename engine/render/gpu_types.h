// C++ mirrors of the GPU structs in shaders/glint_shared.h, and the vertex layouts. The
// static_asserts make layout drift a build error instead of a wrong image.
#pragma once

#include "glint_shared.h"

#include <cstddef>
#include <cstdint>

namespace glint::gpu {

static_assert(sizeof(GlintLight) == 8 * 16, "GlintLight is eight vec4s");
static_assert(offsetof(GlintLight, attenuation) == 5 * 16);
static_assert(offsetof(GlintLight, spot) == 6 * 16);
static_assert(sizeof(GlintMaterial) == 4 * 16, "GlintMaterial is four vec4s");
static_assert(offsetof(GlintMaterial, ke) == 3 * 16);
static_assert(sizeof(GlintSurface) == 5 * 16, "GlintSurface is five vec4s");
static_assert(offsetof(GlintSurface, flags) == 4 * 16);
static_assert(sizeof(GlintFrame) == 64 + 4 * 16, "GlintFrame: mat4 + four vec4s");
static_assert(sizeof(GlintShadowLayer) == 64 + 2 * 16, "GlintShadowLayer: mat4 + two vec4s");
static_assert(sizeof(GlintFrame) <= 128, "push constants: 128 bytes is the guaranteed minimum");

// Vertex for Gouraud and Phong (indexed): locations 0..3 of the stage files.
struct Vertex {
    float position[3];
    float normal[3];
    float tint[3];
    uint32_t material;
};
static_assert(sizeof(Vertex) == 40);

// Vertex for flat shading: locations 0..5. Every polygon has its own vertices; normal and
// light_point are the polygon's. Only the vertex with `lit` = 1 evaluates the model: it is the
// first (Vulkan's provoking) vertex of every triangle of its polygon (the fan's shared corner),
// so a polygon is lit once however many triangles it has.
struct FlatVertex {
    float position[3];
    float normal[3];
    float tint[3];
    uint32_t material;
    float light_point[3];
    uint32_t lit;
};
static_assert(sizeof(FlatVertex) == 56);

// Texture coordinates (vertex buffer binding 1, location 6 of every stage file): TEXCOORD_0 and
// TEXCOORD_1. Scenes without surface inputs bind one zero element at stride 0.
struct VertexUv {
    float uv0[2];
    float uv1[2];
};
static_assert(sizeof(VertexUv) == 16);

} // namespace glint::gpu
