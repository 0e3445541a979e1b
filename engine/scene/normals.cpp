// Face normals (Newell) and vertex normals (kept, averaged with optional creases, or per face).
#include "scene/normals.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <unordered_map>
#include <utility>

namespace glint {

namespace {

bool usable(const dvec3& n) {
    const double len = glm::length(n);
    return std::isfinite(len) && len > 0;
}

// The vertex normal from a sum of unit face normals, or `fallback` when the sum vanishes (no
// usable face, or faces that cancel, like two back-to-back sheets).
dvec3 finish(const dvec3& sum, const dvec3& fallback) {
    const double len = glm::length(sum);
    if (std::isfinite(len) && len > 1e-12) return sum / len;
    return fallback;
}

// Exact position match on the bit patterns, with -0 folded onto +0 (they compare equal, and a
// mirrored or rotated coordinate easily comes out as -0).
struct PositionKey {
    uint64_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};

uint64_t key_bits(double d) { return std::bit_cast<uint64_t>(d == 0 ? 0.0 : d); }

struct PositionKeyHash {
    size_t operator()(const PositionKey& k) const {
        uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
        h = (h ^ (h >> 29) ^ k.y) * 0xBF58476D1CE4E5B9ull;
        h = (h ^ (h >> 32) ^ k.z) * 0x94D049BB133111EBull;
        return size_t(h ^ (h >> 31));
    }
};

// For every position: the faces that use it (each face once, in face order), where positions
// that are exactly equal count as one.
struct Welded {
    std::vector<uint32_t> group;      // per vertex
    std::vector<uint32_t> offsets{0}; // per group: faces[offsets[g] .. offsets[g+1])
    std::vector<uint32_t> faces;
};

Welded weld(const Mesh& mesh) {
    Welded w;
    std::unordered_map<PositionKey, uint32_t, PositionKeyHash> ids;
    w.group.reserve(mesh.positions.size());
    for (const dvec3& p : mesh.positions) {
        const PositionKey key{key_bits(p.x), key_bits(p.y), key_bits(p.z)};
        w.group.push_back(ids.try_emplace(key, uint32_t(ids.size())).first->second);
    }
    // Counting sort of (group, face) pairs; `last` drops a face's repeated use of one group.
    const size_t groups = ids.size();
    std::vector<uint32_t> count(groups + 1, 0), last(groups, UINT32_MAX);
    for (size_t f = 0; f < mesh.face_count(); ++f)
        for (uint32_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k) {
            const uint32_t g = w.group[mesh.face_indices[k]];
            if (last[g] != f) last[g] = uint32_t(f), ++count[g + 1];
        }
    for (size_t g = 0; g < groups; ++g) count[g + 1] += count[g];
    w.offsets = count;
    w.faces.resize(count[groups]);
    std::fill(last.begin(), last.end(), UINT32_MAX);
    for (size_t f = 0; f < mesh.face_count(); ++f)
        for (uint32_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k) {
            const uint32_t g = w.group[mesh.face_indices[k]];
            if (last[g] != f) last[g] = uint32_t(f), w.faces[count[g]++] = uint32_t(f);
        }
    return w;
}

std::vector<dvec3> face_normals(const Mesh& mesh) {
    std::vector<dvec3> normals(mesh.face_count());
    for (size_t f = 0; f < normals.size(); ++f) normals[f] = face_normal(mesh, f);
    return normals;
}

// One averaged normal per vertex, no creases.
std::vector<dvec3> smooth_normals(const Mesh& mesh, const Welded& w, const std::vector<dvec3>& fn) {
    std::vector<dvec3> normals(mesh.positions.size());
    for (size_t v = 0; v < normals.size(); ++v) {
        const uint32_t g = w.group[v];
        dvec3 sum(0), fallback(0, 1, 0);
        bool have_fallback = false;
        for (uint32_t k = w.offsets[g]; k < w.offsets[g + 1]; ++k) {
            const dvec3& n = fn[w.faces[k]];
            sum += n;
            if (!have_fallback && usable(n)) fallback = n, have_fallback = true;
        }
        normals[v] = finish(sum, fallback);
    }
    return normals;
}

// Builds a mesh whose vertex for corner k of face f is (original vertex, normal), sharing a
// vertex between corners whose original vertex and normal are bit-identical.
class SplitBuilder {
public:
    explicit SplitBuilder(const Mesh& mesh) : mesh_(mesh), copies_(mesh.positions.size()) {
        out_.face_offsets = mesh.face_offsets;
        out_.face_indices.reserve(mesh.face_indices.size());
    }
    void corner(uint32_t v, const dvec3& normal) {
        for (const auto& [n, index] : copies_[v])
            if (n == normal) {
                out_.face_indices.push_back(index);
                return;
            }
        const uint32_t index = uint32_t(out_.positions.size());
        out_.positions.push_back(mesh_.positions[v]);
        out_.normals.push_back(normal);
        if (mesh_.colors.size() == mesh_.positions.size()) out_.colors.push_back(mesh_.colors[v]);
        if (mesh_.uv0.size() == mesh_.positions.size()) out_.uv0.push_back(mesh_.uv0[v]);
        if (mesh_.uv1.size() == mesh_.positions.size()) out_.uv1.push_back(mesh_.uv1[v]);
        copies_[v].push_back({normal, index});
        out_.face_indices.push_back(index);
    }
    Mesh take() { return std::move(out_); }

private:
    const Mesh& mesh_;
    std::vector<std::vector<std::pair<dvec3, uint32_t>>> copies_;
    Mesh out_;
};

Mesh averaged(const Mesh& mesh, double crease_deg) {
    const std::vector<dvec3> fn = face_normals(mesh);
    const Welded w = weld(mesh);
    const std::vector<dvec3> smooth = smooth_normals(mesh, w, fn);
    if (!(crease_deg > 0 && crease_deg < 180)) {
        Mesh out = mesh;
        out.normals = smooth;
        return out;
    }
    // Faces within crease_deg (inclusive, with a little slack so a 90-degree crease keeps a
    // cube's 90-degree edges) join a face's sum at each of its corners.
    const double cos_limit = std::cos(crease_deg * glm::pi<double>() / 180) - 1e-12;
    SplitBuilder builder(mesh);
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        for (uint32_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k) {
            const uint32_t v = mesh.face_indices[k];
            if (!usable(fn[f])) { // no angle to compare: take the plain average
                builder.corner(v, smooth[v]);
                continue;
            }
            const uint32_t g = w.group[v];
            dvec3 sum(0);
            for (uint32_t j = w.offsets[g]; j < w.offsets[g + 1]; ++j) {
                const dvec3& n = fn[w.faces[j]];
                if (usable(n) && glm::dot(fn[f], n) >= cos_limit) sum += n;
            }
            builder.corner(v, finish(sum, fn[f]));
        }
    }
    return builder.take();
}

Mesh faceted(const Mesh& mesh) {
    SplitBuilder builder(mesh);
    for (size_t f = 0; f < mesh.face_count(); ++f) {
        dvec3 n = face_normal(mesh, f);
        if (!usable(n)) n = {0, 1, 0};
        for (uint32_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k)
            builder.corner(mesh.face_indices[k], n);
    }
    return builder.take();
}

// The mesh's own normals, normalized; unusable ones replaced by the averaged normal.
Mesh repaired(const Mesh& mesh) {
    Mesh out = mesh;
    std::vector<dvec3> smooth;
    for (size_t v = 0; v < out.normals.size(); ++v) {
        dvec3& n = out.normals[v];
        if (usable(n)) {
            n = glm::normalize(n);
            continue;
        }
        if (smooth.empty()) smooth = smooth_normals(mesh, weld(mesh), face_normals(mesh));
        n = smooth[v];
    }
    return out;
}

} // namespace

dvec3 newell_normal(const std::vector<dvec3>& positions, const uint32_t* indices, size_t count) {
    if (count < 3) return dvec3(0);
    // Newell's sums, taken relative to the first vertex (same result, less cancellation far
    // from the origin). n is twice the polygon's area vector.
    const dvec3 origin = positions[indices[0]];
    dvec3 n(0);
    double perimeter2 = 0; // sum of squared edge lengths: the scale a zero area is judged by
    for (size_t i = 0; i < count; ++i) {
        const dvec3 a = positions[indices[i]] - origin;
        const dvec3 b = positions[indices[(i + 1) % count]] - origin;
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
        perimeter2 += glm::dot(b - a, b - a);
    }
    const double len = glm::length(n);
    if (!std::isfinite(len) || !(len > 1e-12 * perimeter2)) return dvec3(0);
    return n / len;
}

dvec3 face_normal(const Mesh& mesh, size_t f) {
    return newell_normal(mesh.positions, mesh.face_indices.data() + mesh.face_offsets[f], mesh.face_size(f));
}

dvec3 face_centroid(const Mesh& mesh, size_t f) {
    const size_t count = mesh.face_size(f);
    if (count == 0) return dvec3(0);
    dvec3 sum(0);
    for (uint32_t k = mesh.face_offsets[f]; k < mesh.face_offsets[f + 1]; ++k)
        sum += mesh.positions[mesh.face_indices[k]];
    return sum / double(count);
}

Mesh with_normals(const Mesh& mesh, NormalMode mode, double crease_deg) {
    switch (mode) {
    case NormalMode::automatic:
        if (!mesh.positions.empty() && mesh.normals.size() == mesh.positions.size()) return repaired(mesh);
        return averaged(mesh, crease_deg);
    case NormalMode::average:
        return averaged(mesh, crease_deg);
    case NormalMode::face:
        return faceted(mesh);
    }
    return averaged(mesh, crease_deg);
}

} // namespace glint
