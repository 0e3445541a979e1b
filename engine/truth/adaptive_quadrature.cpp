#include "truth/adaptive_quadrature.h"

#include "truth/quadrature.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

namespace glint {

namespace {

struct Cell {
    dvec3 value{0.0}; // the rule over the cell's parts
    dvec3 parts[4];   // the rule over each part (2 in 1D), in the order of child()
    double error = 0;
};

// A cell: level (side 2^-level) and integer position; packed so that a map orders it.
constexpr int kMaxLevel = 28;
using Key = uint64_t;
Key key_of(int level, uint64_t ix, uint64_t iy) { return (uint64_t(level) << 58) | (ix << 29) | iy; }
int level_of(Key k) { return int(k >> 58); }
uint64_t ix_of(Key k) { return (k >> 29) & ((1ull << 29) - 1); }
uint64_t iy_of(Key k) { return k & ((1ull << 29) - 1); }

double max_channel(dvec3 d) { return std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}); }

} // namespace

AdaptiveResult adaptive_integrate(int dims, const std::function<dvec3(double, double)>& f, double tolerance,
                                  size_t max_cells) {
    const QuadratureRule& q = gauss_legendre(kAdaptiveOrder);
    AdaptiveResult out;
    // The rule over the square (interval) at (x, y) of side `size`, weighted by its measure.
    auto rule = [&](double x, double y, double size) {
        dvec3 sum(0.0);
        if (dims == 1) {
            for (int i = 0; i < kAdaptiveOrder; ++i) sum += q.weights[i] * f(x + size * q.nodes[i], 0.0);
            out.evaluations += kAdaptiveOrder;
            return sum * size;
        }
        for (int j = 0; j < kAdaptiveOrder; ++j)
            for (int i = 0; i < kAdaptiveOrder; ++i)
                sum += q.weights[i] * q.weights[j] * f(x + size * q.nodes[i], y + size * q.nodes[j]);
        out.evaluations += size_t(kAdaptiveOrder) * kAdaptiveOrder;
        return sum * (size * size);
    };
    const int parts = dims == 1 ? 2 : 4;
    auto child = [&](Key k, int part) {
        return key_of(level_of(k) + 1, 2 * ix_of(k) + uint64_t(part & 1), 2 * iy_of(k) + uint64_t((part >> 1) & 1));
    };
    // A leaf whose rule over the whole cell is `whole`: the rule over its parts, and the error.
    auto leaf = [&](Key k, dvec3 whole) {
        Cell c;
        const double h = std::ldexp(1.0, -level_of(k) - 1);
        for (int part = 0; part < parts; ++part) {
            const Key p = child(k, part);
            c.parts[part] = rule(double(ix_of(p)) * h, double(iy_of(p)) * h, h);
            c.value += c.parts[part];
        }
        c.error = max_channel(c.value - whole);
        return c;
    };
    std::map<Key, Cell> leaves;
    std::vector<std::pair<double, Key>> heap; // by error; entries of split cells are skipped
    double error = 0;
    auto add = [&](Key k, dvec3 whole) {
        const Cell c = leaf(k, whole);
        error += c.error;
        heap.push_back({c.error, k});
        std::push_heap(heap.begin(), heap.end());
        leaves.emplace(k, c);
    };
    // The leaf that holds cell k's area, or 0 with found = false when k is split finer.
    auto holder = [&](Key k, bool* found) {
        for (int l = level_of(k); l >= 0; --l) {
            const int up = level_of(k) - l;
            const Key a = key_of(l, ix_of(k) >> up, iy_of(k) >> up);
            if (leaves.count(a)) {
                *found = true;
                return a;
            }
        }
        *found = false;
        return Key(0);
    };
    // Splits leaf k, first splitting any edge neighbour coarser than k (so that neighbouring
    // leaves differ by one level at most: an edge that passes between a cell's rule points is then
    // seen in a neighbour of at most twice its size, and the estimates stay honest).
    std::function<void(Key)> split = [&](Key k) {
        const int level = level_of(k);
        const int64_t n = int64_t(1) << level;
        const int64_t offsets[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
        for (int d = 0; d < (dims == 1 ? 2 : 4); ++d) {
            const int64_t nx = int64_t(ix_of(k)) + offsets[d][0], ny = int64_t(iy_of(k)) + offsets[d][1];
            if (nx < 0 || ny < 0 || nx >= n || ny >= n) continue;
            for (;;) {
                bool found;
                const Key h = holder(key_of(level, uint64_t(nx), uint64_t(ny)), &found);
                if (!found || level_of(h) >= level) break;
                split(h);
            }
        }
        const Cell c = leaves.at(k);
        leaves.erase(k);
        error -= c.error;
        for (int part = 0; part < parts; ++part) add(child(k, part), c.parts[part]);
    };
    add(key_of(0, 0, 0), rule(0.0, 0.0, 1.0));
    while (error > tolerance && leaves.size() + size_t(parts - 1) <= max_cells && !heap.empty()) {
        std::pop_heap(heap.begin(), heap.end());
        const Key k = heap.back().second;
        heap.pop_back();
        if (!leaves.count(k) || level_of(k) >= kMaxLevel) continue;
        split(k);
    }
    // The sums afresh (the running one drifts by rounding), in the map's order: deterministic.
    error = 0;
    for (const auto& [k, c] : leaves) {
        out.value += c.value;
        error += c.error;
    }
    out.error = error;
    out.cells = leaves.size();
    out.converged = error <= tolerance;
    return out;
}

} // namespace glint
