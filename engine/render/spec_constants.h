// The values of every GLINT_SC_* specialisation constant as one struct, and the map entries that
// tie each id (shaders/glint_shared.h) to its field by offsetof, so ids and fields cannot drift.
#pragma once

#include "render/gpu_types.h"
#include "render/variant_key.h"

#include <vulkan/vulkan.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

namespace glint {

struct SpecValues {
    uint32_t directional_count = 0;
    uint32_t point_count = 0;
    uint32_t spot_count = 0;
    uint32_t blinn = 0;
    uint32_t infinite_viewer = 0;
    uint32_t two_sided = 0;
    uint32_t specular = 1;
    uint32_t clamp_vertex = 0;
    uint32_t lights_in_uniform = 0;
    uint32_t light_capacity = 1;
    uint32_t range_mask = 0;
    uint32_t smooth_mask = 0;
    uint32_t tinted = 1;
    uint32_t surface = 0;
    uint32_t tone_map = 0;       // GLINT_TONE_MAP_*
    float exposure_scale = 1.0f; // 2^EV
    uint32_t hdr = 0;
    uint32_t shadow_filter = 0; // GLINT_SHADOW_*
    uint32_t shadow_mask = 0;
};

static_assert(uint32_t(ToneMap::none) == gpu::GLINT_TONE_MAP_NONE);
static_assert(uint32_t(ToneMap::khr_pbr_neutral) == gpu::GLINT_TONE_MAP_KHR_PBR_NEUTRAL);
static_assert(uint32_t(ToneMap::aces) == gpu::GLINT_TONE_MAP_ACES);

inline constexpr std::array<VkSpecializationMapEntry, 19> kSpecEntries{{
    {gpu::GLINT_SC_DIRECTIONAL_COUNT, offsetof(SpecValues, directional_count), 4},
    {gpu::GLINT_SC_POINT_COUNT, offsetof(SpecValues, point_count), 4},
    {gpu::GLINT_SC_SPOT_COUNT, offsetof(SpecValues, spot_count), 4},
    {gpu::GLINT_SC_BLINN, offsetof(SpecValues, blinn), 4},
    {gpu::GLINT_SC_INFINITE_VIEWER, offsetof(SpecValues, infinite_viewer), 4},
    {gpu::GLINT_SC_TWO_SIDED, offsetof(SpecValues, two_sided), 4},
    {gpu::GLINT_SC_SPECULAR, offsetof(SpecValues, specular), 4},
    {gpu::GLINT_SC_CLAMP_VERTEX, offsetof(SpecValues, clamp_vertex), 4},
    {gpu::GLINT_SC_LIGHTS_IN_UNIFORM, offsetof(SpecValues, lights_in_uniform), 4},
    {gpu::GLINT_SC_LIGHT_CAPACITY, offsetof(SpecValues, light_capacity), 4},
    {gpu::GLINT_SC_RANGE_MASK, offsetof(SpecValues, range_mask), 4},
    {gpu::GLINT_SC_SMOOTH_MASK, offsetof(SpecValues, smooth_mask), 4},
    {gpu::GLINT_SC_TINTED, offsetof(SpecValues, tinted), 4},
    {gpu::GLINT_SC_SURFACE, offsetof(SpecValues, surface), 4},
    {gpu::GLINT_SC_TONE_MAP, offsetof(SpecValues, tone_map), 4},
    {gpu::GLINT_SC_EXPOSURE_SCALE, offsetof(SpecValues, exposure_scale), 4},
    {gpu::GLINT_SC_HDR, offsetof(SpecValues, hdr), 4},
    {gpu::GLINT_SC_SHADOW_FILTER, offsetof(SpecValues, shadow_filter), 4},
    {gpu::GLINT_SC_SHADOW_MASK, offsetof(SpecValues, shadow_mask), 4},
}};
static_assert(kSpecEntries.size() * 4 == sizeof(SpecValues), "every SpecValues field has an entry");

inline SpecValues spec_values(const VariantKey& k) {
    SpecValues v;
    v.directional_count = k.counts.directional;
    v.point_count = k.counts.point;
    v.spot_count = k.counts.spot;
    v.blinn = k.blinn;
    v.infinite_viewer = k.infinite_viewer;
    v.two_sided = k.two_sided;
    v.specular = k.specular;
    v.clamp_vertex = k.clamp_vertex;
    v.lights_in_uniform = k.lights_in_uniform;
    v.light_capacity = k.lights_in_uniform ? std::max(k.counts.total(), 1u) : 1u;
    v.range_mask = k.range_mask;
    v.smooth_mask = k.smooth_mask;
    v.tinted = k.tinted;
    v.surface = k.surface;
    v.tone_map = uint32_t(k.tone_map);
    v.exposure_scale = std::bit_cast<float>(k.exposure_bits);
    v.hdr = k.hdr;
    v.shadow_filter = k.shadow_filter;
    v.shadow_mask = k.shadow_mask;
    return v;
}

// Points into `values`: keep both alive while the pipeline is created.
inline VkSpecializationInfo spec_info(const SpecValues& values) {
    VkSpecializationInfo info{};
    info.mapEntryCount = uint32_t(kSpecEntries.size());
    info.pMapEntries = kSpecEntries.data();
    info.dataSize = sizeof(SpecValues);
    info.pData = &values;
    return info;
}

} // namespace glint
