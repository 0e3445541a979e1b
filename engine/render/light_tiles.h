// Which lights reach which part of the screen: the CPU side of per-tile light culling (Phong).
//
// The image is cut into square tiles. For each tile, the world-space box of every triangle whose
// projection touches it bounds the surface points the tile can show, and a light is dropped from
// the tile when its contribution is provably zero everywhere in that box:
//   - a spot light whose cone (GL cutoff, or the smooth form's outer cone) misses the box,
//   - a light with a glTF range window that ends before the box.
// Dropping a light whose contribution is exactly zero leaves every pixel's sum, and so the image,
// byte-identical (tests/light_tiles_test.cpp holds the renderer to that).
//
// With cutoff > 0 (`--light-cutoff E`, E/255 in linear colour) a tile also drops the lights whose
// bounded contribution over the box, f_att(nearest distance) * (Ka*Ia + Kd*Id + Ks*Is) with the
// tile's largest material coefficients, is smallest, as long as those bounds add up to at most
// `cutoff`. So no pixel's colour changes by more than cutoff in any channel; in 8-bit output, by
// at most ceil(E) levels.
//
// Tiles with the same light set that line up are merged into rectangles; the renderer draws each
// rectangle with a scissor, only the triangles that touch it, and a pipeline for its light set.
#pragma once

#include "model/punctual.h"
#include "scene/world.h"

#include <glint/scene.h>

#include <cstdint>
#include <vector>

namespace glint {

struct LightTileOptions {
    int tile = 32;       // tile side in pixels
    double cutoff = 0.0; // total bounded contribution a tile may drop, linear colour (E / 255)
    // Per world triangle, 1 for the triangles to plan for (the Phong objects'); null: all.
    const std::vector<uint8_t>* triangles = nullptr;
};

struct LightRect {
    int x = 0, y = 0, width = 0, height = 0; // pixels, inside the image
    uint32_t set = 0;                        // index into LightTilePlan::sets
    std::vector<uint32_t> triangles;         // triangles that may touch the rectangle, in mesh order
};

struct LightTilePlan {
    std::vector<std::vector<uint32_t>> sets; // light indices (ascending, so stored order is kept)
    std::vector<LightRect> rects;            // cover the image exactly once
    // Light evaluations per pixel, averaged over tiles (a tile counts by its pixels): the full
    // scene's count, and what the plan keeps.
    double lights_per_pixel_full = 0;
    double lights_per_pixel_kept = 0;
    bool trivial() const { return sets.size() <= 1; } // every tile keeps every light: cull nothing
};

// view_proj maps world space to Vulkan clip space (y down, depth 0..1), as pack_frame's.
LightTilePlan plan_light_tiles(const WorldMesh& world, const std::vector<PunctualLight>& lights,
                               const std::vector<Material>& materials, const dmat4& view_proj, int width, int height,
                               const LightTileOptions& options);

} // namespace glint
