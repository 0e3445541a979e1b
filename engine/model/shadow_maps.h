// Shadow maps as a model: where each map looks from, and how a surface point reads it. No Vulkan:
// the renderer draws the layers this plan describes (render/shadow_pass.h), the CPU twin fills the
// same layers by casting a ray through every texel centre (truth/shadow_emulation.h), and both
// read them with the one lookup rule below, written twice: here and in shaders/shadow.glsl.
//
// Layers: every shadowed light owns consecutive layers of one depth array, all resolution^2.
// - directional: 1 orthographic layer, fitted around the scene's bounds (stable as the camera
//   moves; no cascades);
// - spot whose cone (GL cutoff, or the smooth form's outer cone) is at most kMaxSpotMapDeg from
//   the axis: 1 perspective layer whose square frustum holds the cone;
// - point, area sample, and wider spot: 6 perspective layers of 90 degrees (a cube), faces
//   +X, -X, +Y, -Y, +Z, -Z, the face picked by the largest component of P - light.
// Depth is stored as the rasteriser writes it (Vulkan's [0,1] z); the lookup linearises it to the
// distance along the layer's axis, so bias and comparisons are in scene units.
//
// Lookup at a point P with unit normal N and unit L toward the light:
//   d   = P's depth along the layer's axis; t = the texel footprint there (world units)
//   off = t * (bias + slope_bias * min(tan(angle(N, L)), 10))
//   lit(texel) = stored depth(texel) >= d - off        (texels outside the map clamp to its edge)
// filtered by ShadowFilter: none reads P's texel; pcf averages the 3x3 texels around it; smooth
// weights 4x4 texels by the tent that bilinear taps at offsets -1, 0, 1 add up to (a visibility
// that is continuous in P). The visibility multiplies the light's diffuse and specular terms
// (model/lighting.h); the light's ambient term is not shadowed.
#pragma once

#include "model/punctual.h"

#include <glint/scene.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace glint {

inline constexpr double kMaxSpotMapDeg = 75.0; // wider spots get a cube
inline constexpr double kMaxSlopeTan = 10.0;   // the slope-scaled bias's cap on tan(angle(N, L))

struct ShadowLayer {
    dmat4 view{1.0};      // world -> the layer's eye space (looks down -Z)
    dmat4 view_proj{1.0}; // world -> clip; the viewport is the whole layer, (0,0) at texel (0,0)
    bool orthographic = false;
    double near_plane = 0, far_plane = 1;
    double texel_scale = 0; // a texel's world size: orthographic, this; perspective, this x depth
    dvec3 origin{0.0};      // perspective: the eye (a cube's faces share it)
};

struct ShadowCaster {
    int32_t first_layer = -1; // -1: the light casts no shadow
    uint32_t layers = 0;      // 1 or 6 (a cube)
};

struct ShadowPlan {
    ShadowSettings settings;
    std::vector<ShadowLayer> layers;
    std::vector<ShadowCaster> casters; // parallel to the punctual lights it was planned for
    bool empty() const { return layers.empty(); }
};

// The lights that cast (casts_shadows) get layers; `lights` are the scene's punctual lights
// (punctual_lights(), whose `source` names the scene light each comes from). lo and hi bound
// every surface that can cast or receive.
ShadowPlan plan_shadows(const Scene& scene, const std::vector<PunctualLight>& lights, dvec3 lo, dvec3 hi);

// The plan a frame uses: none when !scene_has_shadows(scene), else plan_shadows() around the box
// of `positions` (the world mesh's vertices: every surface that is drawn). The GPU renderer and
// its CPU twin (truth/pipeline_reference.cpp) both call this, so their layers are the same.
ShadowPlan plan_frame_shadows(const Scene& scene, const std::vector<PunctualLight>& lights,
                              const std::vector<dvec3>& positions);

// The layer of `caster` that holds P: its one layer, or for a cube the face of P - the cube's eye.
uint32_t shadow_layer_for(const ShadowPlan& plan, const ShadowCaster& caster, dvec3 P);

// Depth as stored (the [0,1] z of the clip position) -> depth along the layer's axis.
double linear_shadow_depth(const ShadowLayer& layer, double stored);

// The stored depth of texel (x, y) of a layer (x, y already clamped to the map).
using ShadowFetch = std::function<double(uint32_t layer, int x, int y)>;

// Visibility in [0, 1] of `light` (shadowed by `caster`) at P, as the shaders compute it.
double shadow_visibility(const ShadowPlan& plan, const ShadowCaster& caster, dvec3 P, dvec3 N, dvec3 L,
                         const ShadowFetch& fetch);

// Bytes of the depth array the plan needs (4 per texel).
double shadow_map_bytes(const ShadowPlan& plan);

const char* shadow_filter_name(ShadowFilter f);

} // namespace glint
