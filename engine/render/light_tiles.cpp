#include "render/light_tiles.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>

namespace glint {

namespace {

// Margins that make every "provably zero" test hold for the shader's float arithmetic too: the
// GPU interpolates float positions and computes cos angles and distances in float (errors of a
// few 1e-7, relative); these margins are orders of magnitude larger and cost nothing visible.
constexpr double kAngleMargin = 1e-3;    // radians added to a cone's half angle
constexpr double kRelativeMargin = 1e-4; // of a distance
constexpr double kAbsoluteMargin = 1e-4; // scene units

struct Box {
    dvec3 lo{std::numeric_limits<double>::infinity()};
    dvec3 hi{-std::numeric_limits<double>::infinity()};
    bool empty() const { return lo.x > hi.x; }
    void add(dvec3 p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
};

// A triangle's box and its material's coefficients (ka, kd times its largest vertex tint).
struct Tile {
    Box box;
    dvec3 ka{0}, kd{0}, ks{0};
};

double distance_to_box(dvec3 p, const Box& b) {
    dvec3 d = glm::max(glm::max(b.lo - p, p - b.hi), dvec3(0.0));
    return glm::length(d);
}

// Cosine of the cone outside which the spot contributes exactly 0, or nothing when it has no
// cone narrower than a half space (then it is never culled by angle).
bool zero_outside_cone(const PunctualLight& l, double* cos_outer) {
    if (l.kind != PunctualKind::spot) return false;
    double c;
    if (l.spot_form == SpotForm::smooth) {
        if (!(l.smooth_scale > 0)) return false;
        c = -l.smooth_offset / l.smooth_scale; // clamp(cd*scale + offset) is 0 for cd <= c
    } else {
        if (l.cos_cutoff < -1.5) return false; // cutoff 180
        c = l.cos_cutoff;                      // factor 0 for cd < c
    }
    if (!(c > 0.0) || c > 1.0) return false; // a cone of 90 degrees or more: no test
    *cos_outer = c;
    return true;
}

// True when the box's bounding sphere lies outside the cone (apex p, unit axis a, half angle of
// cosine cos_outer), with the margins above. "Cull that cone" (Wronski 2017): the signed
// distance from the sphere's centre to the cone's boundary line is a lower bound of its distance
// to the cone.
bool box_outside_cone(const Box& b, dvec3 p, dvec3 a, double cos_outer) {
    dvec3 c = 0.5 * (b.lo + b.hi);
    double r = 0.5 * glm::length(b.hi - b.lo);
    dvec3 v = c - p;
    double v_len = glm::length(v);
    r = r * (1.0 + kRelativeMargin) + kAbsoluteMargin * (1.0 + v_len);
    double theta = std::acos(std::clamp(cos_outer, -1.0, 1.0)) + kAngleMargin;
    if (theta >= 0.5 * 3.14159265358979323846) return false;
    double v1 = glm::dot(v, a);
    double perp = std::sqrt(std::max(v_len * v_len - v1 * v1, 0.0));
    double dist = std::cos(theta) * perp - v1 * std::sin(theta);
    return dist > r;
}

bool zero_on_box(const PunctualLight& l, const Box& b) {
    if (l.kind == PunctualKind::directional) return false;
    if (l.range > 0) {
        double d = distance_to_box(l.position, b);
        if (d > l.range * (1.0 + kRelativeMargin) + kAbsoluteMargin) return true; // window 0 at D >= range
    }
    double cos_outer = 0;
    if (zero_outside_cone(l, &cos_outer) && box_outside_cone(b, l.position, l.direction, cos_outer)) return true;
    return false;
}

double max3(dvec3 v) { return std::max(v.x, std::max(v.y, v.z)); }

// An upper bound of the light's contribution, in any channel, at any point of the box.
double bound_on_box(const PunctualLight& l, const Tile& t) {
    double terms = max3(t.ka * l.ambient + t.kd * l.diffuse + t.ks * l.specular);
    if (l.kind == PunctualKind::directional) return terms * (1.0 + kRelativeMargin);
    double d = std::max(distance_to_box(l.position, t.box) * (1.0 - kRelativeMargin) - kAbsoluteMargin, 1e-4);
    double denom = l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d;
    if (!(denom > 0)) return std::numeric_limits<double>::infinity();
    return terms / denom * (1.0 + kRelativeMargin);
}

} // namespace

LightTilePlan plan_light_tiles(const WorldMesh& w, const std::vector<PunctualLight>& lights,
                               const std::vector<Material>& materials, const dmat4& view_proj, int width, int height,
                               const LightTileOptions& opt) {
    LightTilePlan plan;
    const int T = std::max(opt.tile, 1);
    const int ntx = (width + T - 1) / T, nty = (height + T - 1) / T;
    std::vector<std::vector<uint32_t>> tile_triangles(size_t(ntx) * nty);

    // Each triangle's range of tiles (inclusive; empty when it is off screen), and which lights
    // can reach its box (and, with a cutoff, a bound of each one's contribution there).
    struct TileSpan {
        int x0, y0, x1, y1;
    };
    const size_t nt = w.triangle_count(), nl = lights.size();
    std::vector<TileSpan> spans(nt);
    std::vector<uint8_t> reaches(nt * nl, 0);
    std::vector<double> bounds(opt.cutoff > 0 ? nt * nl : 0, 0.0);
    for (size_t t = 0; t < nt; ++t) {
        if (opt.triangles && !(*opt.triangles)[t]) {
            spans[t] = {0, 0, -1, -1};
            continue;
        }
        const uint32_t* v = &w.triangles[3 * t];
        bool behind = false;
        double minx = 1e300, miny = 1e300, maxx = -1e300, maxy = -1e300;
        Tile tri;
        dvec3 tint(0.0);
        for (int k = 0; k < 3; ++k) {
            dvec3 p = w.positions[v[k]];
            tri.box.add(p);
            tint = glm::max(tint, w.tints[v[k]]);
            glm::dvec4 c = view_proj * glm::dvec4(p, 1.0);
            if (!(c.w > 1e-9)) {
                behind = true;
                continue;
            }
            double x = (c.x / c.w * 0.5 + 0.5) * width, y = (c.y / c.w * 0.5 + 0.5) * height;
            minx = std::min(minx, x);
            maxx = std::max(maxx, x);
            miny = std::min(miny, y);
            maxy = std::max(maxy, y);
        }
        TileSpan s{0, 0, ntx - 1, nty - 1}; // a vertex at or behind the eye: it may cover anything
        if (!behind) {
            // One pixel of slack for rasterisation rules and float rounding.
            s.x0 = std::max(int(std::floor((minx - 1.0) / T)), 0);
            s.x1 = std::min(int(std::floor((maxx + 1.0) / T)), ntx - 1);
            s.y0 = std::max(int(std::floor((miny - 1.0) / T)), 0);
            s.y1 = std::min(int(std::floor((maxy + 1.0) / T)), nty - 1);
        }
        spans[t] = s;
        if (s.x0 > s.x1 || s.y0 > s.y1) continue;
        const Material& m = materials.at(w.materials[v[0]]);
        tri.ka = m.ka * tint;
        tri.kd = m.kd * tint;
        tri.ks = m.ks;
        for (size_t i = 0; i < nl; ++i) {
            reaches[t * nl + i] = !zero_on_box(lights[i], tri.box);
            if (opt.cutoff > 0 && reaches[t * nl + i]) bounds[t * nl + i] = bound_on_box(lights[i], tri);
        }
        for (int ty = s.y0; ty <= s.y1; ++ty)
            for (int tx = s.x0; tx <= s.x1; ++tx) tile_triangles[size_t(ty) * ntx + tx].push_back(uint32_t(t));
    }

    // The light set of each tile; sets are numbered in order of first appearance.
    std::map<std::vector<uint32_t>, uint32_t> set_ids;
    std::vector<int64_t> tile_set(tile_triangles.size(), -1);
    double full = 0, kept = 0, pixels = 0;
    std::vector<uint8_t> reach(nl);
    std::vector<double> bound(nl);
    for (int ty = 0; ty < nty; ++ty)
        for (int tx = 0; tx < ntx; ++tx) {
            const std::vector<uint32_t>& tris = tile_triangles[size_t(ty) * ntx + tx];
            if (tris.empty()) continue; // nothing drawn there: takes a neighbour's set below
            std::fill(reach.begin(), reach.end(), 0);
            std::fill(bound.begin(), bound.end(), 0.0);
            for (uint32_t t : tris)
                for (size_t i = 0; i < nl; ++i) {
                    reach[i] |= reaches[t * nl + i];
                    if (opt.cutoff > 0) bound[i] = std::max(bound[i], bounds[t * nl + i]);
                }
            std::vector<uint32_t> set;
            std::vector<std::pair<double, uint32_t>> droppable;
            for (uint32_t i = 0; i < nl; ++i) {
                if (!reach[i]) continue;
                set.push_back(i);
                if (opt.cutoff > 0) droppable.push_back({bound[i], i});
            }
            if (opt.cutoff > 0) {
                // The weakest first, while their bounds add up to at most the cutoff.
                std::sort(droppable.begin(), droppable.end());
                double sum = 0;
                std::vector<uint32_t> drop;
                for (auto [b, i] : droppable) {
                    if (!(sum + b <= opt.cutoff)) break;
                    sum += b;
                    drop.push_back(i);
                }
                std::sort(drop.begin(), drop.end());
                std::vector<uint32_t> rest;
                std::set_difference(set.begin(), set.end(), drop.begin(), drop.end(), std::back_inserter(rest));
                set.swap(rest);
            }
            double px = double(std::min(T, width - tx * T)) * double(std::min(T, height - ty * T));
            full += px * double(nl);
            kept += px * double(set.size());
            pixels += px;
            auto it = set_ids.emplace(set, uint32_t(set_ids.size())).first;
            tile_set[size_t(ty) * ntx + tx] = it->second;
        }
    plan.lights_per_pixel_full = pixels > 0 ? full / pixels : double(lights.size());
    plan.lights_per_pixel_kept = pixels > 0 ? kept / pixels : double(lights.size());
    plan.sets.resize(set_ids.size());
    for (auto& [set, id] : set_ids) plan.sets[id] = set;
    if (plan.sets.empty()) plan.sets.push_back({});
    if (plan.sets.size() == 1) {
        // Nothing to gain: one rectangle, every triangle.
        LightRect r{0, 0, width, height, 0, {}};
        r.triangles.resize(nt);
        for (size_t t = 0; t < nt; ++t) r.triangles[t] = uint32_t(t);
        plan.rects.push_back(std::move(r));
        return plan;
    }
    // Empty tiles take the set of the tile before them (row-major), or set 0, so that they merge.
    int64_t last = 0;
    for (int64_t& s : tile_set) {
        if (s < 0) s = last;
        last = s;
    }

    // Runs of equal sets along each row, merged downward while the run below matches exactly.
    struct Run {
        int x0, x1, y0, y1;
        uint32_t set;
    };
    std::vector<Run> done, open;
    for (int ty = 0; ty < nty; ++ty) {
        std::vector<Run> row;
        for (int tx = 0; tx < ntx;) {
            int64_t s = tile_set[size_t(ty) * ntx + tx];
            int end = tx;
            while (end + 1 < ntx && tile_set[size_t(ty) * ntx + end + 1] == s) ++end;
            row.push_back({tx, end, ty, ty, uint32_t(s)});
            tx = end + 1;
        }
        std::vector<Run> next;
        for (Run& r : row) {
            auto it = std::find_if(open.begin(), open.end(),
                                   [&](const Run& o) { return o.x0 == r.x0 && o.x1 == r.x1 && o.set == r.set; });
            if (it != open.end()) {
                it->y1 = ty;
                next.push_back(*it);
                open.erase(it);
            } else {
                next.push_back(r);
            }
        }
        done.insert(done.end(), open.begin(), open.end());
        open.swap(next);
    }
    done.insert(done.end(), open.begin(), open.end());
    std::sort(done.begin(), done.end(),
              [](const Run& a, const Run& b) { return a.y0 != b.y0 ? a.y0 < b.y0 : a.x0 < b.x0; });
    for (const Run& r : done) {
        LightRect rect;
        rect.x = r.x0 * T;
        rect.y = r.y0 * T;
        rect.width = std::min((r.x1 + 1) * T, width) - rect.x;
        rect.height = std::min((r.y1 + 1) * T, height) - rect.y;
        rect.set = r.set;
        for (size_t t = 0; t < nt; ++t) {
            const TileSpan& s = spans[t];
            if (s.x0 <= r.x1 && s.x1 >= r.x0 && s.y0 <= r.y1 && s.y1 >= r.y0) rect.triangles.push_back(uint32_t(t));
        }
        plan.rects.push_back(std::move(rect));
    }
    return plan;
}

} // namespace glint
