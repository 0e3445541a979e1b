// Shadow maps on the CPU, for the CPU twin (truth/pipeline_reference.h) and the error model: the
// layers of a ShadowPlan filled as the GPU's depth pass fills them, read with the GPU's own rule
// (model/shadow_maps.h: shadow_visibility).
//
// Texel (x, y) of a layer holds what the rasteriser writes there: the ray through the texel centre
// (clip x = (x + 0.5) / res * 2 - 1, the same for y) from the layer's near plane to its far plane
// (orthographic: parallel to the layer's axis; perspective: on the line from the layer's eye, so
// what lies nearer than the near plane is clipped, as the rasteriser clips it) meets the world's
// triangles (every one casts: no culling, no alpha masks); its nearest hit, projected with the
// layer's view_proj, gives clip z / w rounded to float. 1.0 where the ray meets nothing.
//
// Texels are cast lazily, in tiles of kEmulationTile^2, the first time a lookup needs one, so a
// 64^2 image does not pay for a 1024^2 map. Thread-safe: a tile is cast outside any lock and
// published with one compare-and-swap (two threads may cast the same tile; both get the same
// bytes, one copy is kept), so the result does not depend on the thread count.
#pragma once

#include "model/lighting.h"
#include "model/shadow_maps.h"
#include "scene/world.h"
#include "truth/raycast.h"

#include <atomic>
#include <memory>
#include <vector>

namespace glint {

inline constexpr int kEmulationTile = 8; // texels per side of a lazily cast tile

class ShadowEmulation final : public LightVisibility {
public:
    // `world` must outlive the emulation (its BVH refers to it). plan.casters is parallel to the
    // punctual lights the plan was made for (the ShadeContext's lights).
    ShadowEmulation(ShadowPlan plan, const WorldMesh& world);
    ~ShadowEmulation() override;

    // shadow_visibility() for a casting light; 1 for a light that casts nothing.
    double operator()(size_t index, dvec3 P, dvec3 N, dvec3 L) const override;

    // The stored depth of texel (x, y) of `layer` (0 <= x, y < resolution), cast on first use.
    double stored_depth(uint32_t layer, int x, int y) const;

    const ShadowPlan& plan() const { return plan_; }
    size_t texels_cast() const { return texels_cast_.load(); } // counts a tile cast twice twice

private:
    struct Layer {
        std::unique_ptr<std::atomic<float*>[]> tiles; // null until cast; owned
    };
    const float* tile(uint32_t layer, int tx, int ty) const;

    ShadowPlan plan_;
    TriangleBvh bvh_;
    int tiles_per_side_ = 0;
    std::vector<Layer> layers_;
    mutable std::atomic<size_t> texels_cast_{0};
};

} // namespace glint
