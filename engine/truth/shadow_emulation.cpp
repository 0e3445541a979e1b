#include "truth/shadow_emulation.h"

#include <algorithm>
#include <cmath>

namespace glint {

ShadowEmulation::ShadowEmulation(ShadowPlan plan, const WorldMesh& world) : plan_(std::move(plan)), bvh_(world) {
    const int res = plan_.settings.resolution;
    tiles_per_side_ = (res + kEmulationTile - 1) / kEmulationTile;
    layers_.resize(plan_.layers.size());
    const size_t tiles = size_t(tiles_per_side_) * size_t(tiles_per_side_);
    for (Layer& l : layers_) {
        l.tiles = std::make_unique<std::atomic<float*>[]>(tiles);
        for (size_t i = 0; i < tiles; ++i) l.tiles[i].store(nullptr, std::memory_order_relaxed);
    }
}

ShadowEmulation::~ShadowEmulation() {
    const size_t tiles = size_t(tiles_per_side_) * size_t(tiles_per_side_);
    for (Layer& l : layers_)
        for (size_t i = 0; i < tiles; ++i) delete[] l.tiles[i].load();
}

const float* ShadowEmulation::tile(uint32_t layer, int tx, int ty) const {
    std::atomic<float*>& slot = layers_[layer].tiles[size_t(ty) * size_t(tiles_per_side_) + size_t(tx)];
    if (const float* t = slot.load(std::memory_order_acquire)) return t;
    const ShadowLayer& l = plan_.layers[layer];
    const int res = plan_.settings.resolution;
    const dmat4 inverse = glm::inverse(l.view_proj);
    auto unproject = [&](double cx, double cy, double z) {
        const glm::dvec4 p = inverse * glm::dvec4(cx, cy, z, 1.0);
        return dvec3(p) / p.w;
    };
    auto* depths = new float[size_t(kEmulationTile) * kEmulationTile];
    size_t cast = 0;
    for (int j = 0; j < kEmulationTile; ++j)
        for (int i = 0; i < kEmulationTile; ++i) {
            const int x = tx * kEmulationTile + i, y = ty * kEmulationTile + j;
            float stored = 1.0f;
            if (x < res && y < res) {
                const double cx = (x + 0.5) / res * 2.0 - 1.0, cy = (y + 0.5) / res * 2.0 - 1.0;
                // From the near plane to the far plane: the depth range the rasteriser keeps.
                const dvec3 a = unproject(cx, cy, 0.0), b = unproject(cx, cy, 1.0);
                const double length = glm::length(b - a);
                const Hit h = bvh_.intersect(Ray{a, (b - a) / length}, 0.0, length);
                if (h.hit()) {
                    const glm::dvec4 c = l.view_proj * glm::dvec4(a + h.t * (b - a) / length, 1.0);
                    stored = float(std::clamp(c.z / c.w, 0.0, 1.0));
                }
                ++cast;
            }
            depths[j * kEmulationTile + i] = stored;
        }
    texels_cast_.fetch_add(cast, std::memory_order_relaxed);
    float* expected = nullptr;
    if (slot.compare_exchange_strong(expected, depths, std::memory_order_acq_rel)) return depths;
    delete[] depths; // another thread cast the same tile first (the same values)
    return expected;
}

double ShadowEmulation::stored_depth(uint32_t layer, int x, int y) const {
    const float* t = tile(layer, x / kEmulationTile, y / kEmulationTile);
    return t[(y % kEmulationTile) * kEmulationTile + (x % kEmulationTile)];
}

double ShadowEmulation::operator()(size_t index, dvec3 P, dvec3 N, dvec3 L) const {
    if (index >= plan_.casters.size() || plan_.casters[index].first_layer < 0) return 1.0;
    return shadow_visibility(plan_, plan_.casters[index], P, N, L,
                             [this](uint32_t layer, int x, int y) { return stored_depth(layer, x, y); });
}

} // namespace glint
