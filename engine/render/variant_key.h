// The pipeline variant key: everything that shapes a pipeline, as two 64-bit words.
//
// bits() (word 0):
//   bits  0-1  shading         0 flat, 1 gouraud, 2 phong        (3 is invalid)
//   bit   2    blinn           (N.H)^n instead of (R.V)^n
//   bit   3    infinite viewer
//   bit   4    two-sided
//   bit   5    specular        0 only for Gouraud with gouraud_specular = false
//   bit   6    clamp vertex    Gouraud only (GL clamps per-vertex colours)
//   bit   7    float target    R32G32B32A32_SFLOAT instead of R8G8B8A8
//   bit   8    srgb            R8G8B8A8_SRGB target (8-bit only)
//   bit   9    msaa 4x
//   bit  10    tinted          the scene has vertex colours other than white
//   bit  11    lights uniform  lights read from the uniform buffer (they fit in it)
//   bit  12    hdr             no clamp to [0,1] (float target only)
//   bits 13-14 tone map        GLINT_TONE_MAP_*: 0 none, 1 khr-pbr-neutral, 2 aces (3 is invalid)
//   bit  15    surface         materials have textures or alpha masks, or sides that differ (glTF)
//   bits 16-27 directional light count   (at most 4095)
//   bits 28-43 point light count, area samples included (at most 65535)
//   bits 44-55 spot light count          (at most 4095)
//   bit  56    cull back       every drawn material culls back faces (glTF doubleSided false)
//   bits 57-58 shadow filter   GLINT_SHADOW_*: 0 no shadow code, 1 none, 2 pcf, 3 smooth
// forms() (word 1): the light forms of the first GLINT_SC_MASKED_LIGHTS lights,
//   bits  0-31 range mask      light i has a glTF range window
//   bits 32-63 smooth mask     light i is a smooth (KHR) spot
// exposure_bits (word 2): the float bits of 2^EV (0x3f800000 for 0 EV)
// shadow_mask (word 3): bit i, light i casts a shadow (the first GLINT_SC_MASKED_LIGHTS lights)
//
// Filters drop bits a variant ignores, so equal pipelines get equal keys: `specular` and
// `clamp vertex` exist only for Gouraud; srgb only with the 8-bit target; hdr only with the float
// target.
#pragma once

#include "model/punctual.h"
#include "model/tone_map.h"

#include <glint/scene.h>

#include <bit>
#include <cstdint>
#include <functional>

namespace glint {

struct VariantKey {
    Shading shading = Shading::phong;
    bool blinn = false;
    bool infinite_viewer = false;
    bool two_sided = false;
    bool specular = true;
    bool clamp_vertex = false;
    bool float_target = false;
    bool srgb = false;
    bool msaa4 = false;
    bool tinted = true;
    bool lights_in_uniform = false;
    bool hdr = false;
    ToneMap tone_map = ToneMap::none;
    uint32_t exposure_bits = 0x3f800000u; // 1.0f
    bool surface = false;
    bool cull_back = false;
    PunctualCounts counts;
    uint32_t range_mask = 0;
    uint32_t smooth_mask = 0;
    uint32_t shadow_filter = 0; // GLINT_SHADOW_*
    uint32_t shadow_mask = 0;

    uint64_t bits() const {
        return uint64_t(shading) | uint64_t(blinn) << 2 | uint64_t(infinite_viewer) << 3 | uint64_t(two_sided) << 4 |
               uint64_t(specular) << 5 | uint64_t(clamp_vertex) << 6 | uint64_t(float_target) << 7 |
               uint64_t(srgb) << 8 | uint64_t(msaa4) << 9 | uint64_t(tinted) << 10 | uint64_t(lights_in_uniform) << 11 |
               uint64_t(hdr) << 12 | uint64_t(tone_map) << 13 | uint64_t(surface) << 15 |
               uint64_t(counts.directional & 0xfff) << 16 | uint64_t(counts.point & 0xffff) << 28 |
               uint64_t(counts.spot & 0xfff) << 44 | uint64_t(cull_back) << 56 | uint64_t(shadow_filter & 3) << 57;
    }
    uint64_t forms() const { return uint64_t(range_mask) | uint64_t(smooth_mask) << 32; }
    bool operator==(const VariantKey& o) const {
        return bits() == o.bits() && forms() == o.forms() && exposure_bits == o.exposure_bits &&
               shadow_mask == o.shadow_mask;
    }
};

struct VariantKeyHash {
    size_t operator()(const VariantKey& k) const {
        return std::hash<uint64_t>()((k.bits() * 0x9e3779b97f4a7c15ull ^ k.forms()) * 0x9e3779b97f4a7c15ull ^
                                     k.exposure_bits ^ uint64_t(k.shadow_mask) << 32);
    }
};

inline constexpr uint32_t kMaxDirectionalLights = 4095;
inline constexpr uint32_t kMaxPointLights = 65535;
inline constexpr uint32_t kMaxSpotLights = 4095;

// What the scene's lights and vertices contribute to the key (render/frame_data.cpp fills it).
struct SceneForms {
    PunctualCounts counts;
    uint32_t range_mask = 0;
    uint32_t smooth_mask = 0;
    bool tinted = true;
    bool surface = false;       // per-fragment material inputs: textures, masks, or sides that differ
    bool cull_back = false;     // every drawn material culls its back faces (pipeline state)
    bool all_two_sided = false; // every drawn material is two-sided (as render.two_sided)
    uint32_t shadow_filter = 0; // GLINT_SHADOW_*: 0 when no light casts
    uint32_t shadow_mask = 0;   // bit i: light i casts (GlintLight.spot2.y >= 0)
};

// lights_in_uniform: the renderer decides, from the light count and the device's uniform limit.
// `shading`: the mode of the objects drawn (the scene's, or an object's own). hdr: a float target
// that keeps values outside [0,1] (ignored for the 8-bit target).
inline VariantKey make_variant_key(const RenderSettings& r, Shading shading, const SceneForms& forms, bool float_target,
                                   bool lights_in_uniform, bool hdr = false) {
    VariantKey k;
    k.shading = shading;
    k.blinn = r.specular == SpecularModel::blinn;
    k.infinite_viewer = r.viewer == Viewer::infinite;
    k.two_sided = r.two_sided || forms.all_two_sided;
    k.specular = shading == Shading::gouraud ? r.gouraud_specular : true;
    k.clamp_vertex = shading == Shading::gouraud && r.clamp_vertex_colors;
    k.float_target = float_target;
    k.srgb = !float_target && r.srgb;
    k.msaa4 = r.msaa == 4;
    k.tinted = forms.tinted;
    k.surface = forms.surface;
    k.cull_back = forms.cull_back;
    k.lights_in_uniform = lights_in_uniform;
    k.hdr = float_target && hdr;
    k.tone_map = r.tone_map;
    k.exposure_bits = std::bit_cast<uint32_t>(exposure_scale(r.exposure));
    k.counts = forms.counts;
    k.range_mask = forms.range_mask;
    k.smooth_mask = forms.smooth_mask;
    k.shadow_filter = forms.shadow_filter;
    k.shadow_mask = forms.shadow_filter ? forms.shadow_mask : 0;
    return k;
}

} // namespace glint
