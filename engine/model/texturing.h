// Textures as material inputs, in C++ (double precision): the CPU twin and the ground truth
// sample a scene's textures through this, the shaders through shade_scene.glsl's
// glint_surface_sample. Both read the same texels; the filters differ where the GPU has a choice
// the CPU does not make (see sample_texture).
#pragma once

#include <glint/scene.h>

#include <glm/glm.hpp>

namespace glint {

// KHR_texture_transform as two rows: u' = dot(row_u, (u, v, 1)), v' = dot(row_v, (u, v, 1)), the
// extension's T * R * S. The GPU packs the same rows (render/frame_data.cpp).
struct UvTransform {
    dvec3 row_u{1, 0, 0};
    dvec3 row_v{0, 1, 0};
};
UvTransform uv_transform(const TextureRef& ref);
dvec2 apply(const UvTransform& t, dvec2 uv);

// sRGB transfer function, decoding (the sRGB standard's piecewise curve, as Vulkan's _SRGB formats).
double srgb_to_linear(double encoded);

// The texel of `texture` at `uv` (glTF convention: (0,0) is the image's top-left corner), RGB
// decoded to linear when the image is sRGB, alpha as stored. Level 0 only (no mipmaps), filtered
// by the sampler's magnification filter (nearest, or bilinear between the four nearest texel
// centres, in linear values as the GPU filters a decoded sRGB image), wrapped by its wrap modes.
glm::dvec4 sample_texture(const Scene& scene, uint32_t texture, dvec2 uv);

// A material's texels at a surface point: base colour (rgb; white without a texture), alpha
// (material alpha x texel alpha) and emissive (white without a texture).
struct SurfaceTexels {
    dvec3 base{1.0};
    double alpha = 1.0;
    dvec3 emissive{1.0};
};
SurfaceTexels surface_texels(const Scene& scene, const Material& m, dvec2 uv0, dvec2 uv1);

// What a material's textures make of it at a surface point with texture coordinates uv0 and uv1:
// ka and kd multiplied by the base-colour texel, ke by the emissive texel. *alpha (if given)
// receives material alpha x base texel alpha. A material without textures comes back unchanged.
Material textured(const Scene& scene, const Material& m, dvec2 uv0, dvec2 uv1, double* alpha = nullptr);

// Whether a fragment of this material at this alpha is a hole (alpha mode MASK, under the cutoff).
inline bool masked_out(const Material& m, double alpha) {
    return m.alpha_mode == AlphaMode::mask && alpha < m.alpha_cutoff;
}

// How a surface's back face is treated: culled (a hole), lit with the flipped normal, or lit as
// the front (the scene's rule when the material does not say).
enum class BackFace : uint8_t { culled, flipped, as_front };
BackFace back_face(const RenderSettings& r, const Material& m);

} // namespace glint
