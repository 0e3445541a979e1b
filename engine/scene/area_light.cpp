// Point samples standing in for an area light (the lecture's distributed light sources).
#include "scene/area_light.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

using glm::dvec2;

struct GridSize {
    int nu, nv;
};

// Grid dimensions for the rect and disk grids (grid and corners patterns). An override N keeps
// the light's aspect |u| : |v| (for a disk, the ratio of its radii); a zero-length axis gets one
// sample.
GridSize grid_size(const Light& light, int override_count) {
    if (override_count <= 0) return {std::max(light.samples_u, 1), std::max(light.samples_v, 1)};
    const double lu = glm::length(light.u), lv = glm::length(light.v);
    if (!(lv > 0)) return {override_count, 1};
    if (!(lu > 0)) return {1, override_count};
    const int nu = std::max(1, int(std::lround(std::sqrt(override_count * lu / lv))));
    const int nv = std::max(1, int(std::lround(double(override_count) / nu)));
    return {nu, nv};
}

// Offset in [-1/2, 1/2] of sample i of n along one axis: cell centres for grid; end-inclusive,
// POV-Ray style, for corners (a single sample sits at the centre).
double axis_offset(int i, int n, SamplePattern pattern) {
    if (pattern == SamplePattern::corners) return n == 1 ? 0.0 : double(i) / (n - 1) - 0.5;
    return (i + 0.5) / n - 0.5;
}

// Shirley and Chiu's concentric map from [-1,1]^2 to the unit disk ("A Low Distortion Map Between
// Disk and Square", 1997): squares around the centre go to rings, preserving area fractions.
dvec2 concentric(double a, double b) {
    if (a == 0 && b == 0) return {0, 0};
    const double quarter = glm::pi<double>() / 4;
    double r, phi;
    if (std::abs(a) > std::abs(b)) {
        r = a;
        phi = quarter * (b / a);
    } else {
        r = b;
        phi = 2 * quarter - quarter * (a / b);
    }
    return {r * std::cos(phi), r * std::sin(phi)};
}

// Point n (n = 0, 1, ...) of Roberts' R2 sequence ("The Unreasonable Effectiveness of
// Quasirandom Sequences", 2018): frac(1/2 + n (1/g, 1/g^2)), g the plastic number (g^3 = g + 1).
// Starting at n = 0 puts the first sample at the centre.
dvec2 r2(int n) {
    const double g = 1.32471795724474602596;
    const double a1 = 1 / g, a2 = 1 / (g * g);
    const double x = 0.5 + a1 * n, y = 0.5 + a2 * n;
    return {x - std::floor(x), y - std::floor(y)};
}

// A point of the unit square [0,1]^2 placed on the light's surface.
dvec3 place(const Light& light, dvec2 s) {
    switch (light.area_shape) {
    case AreaShape::rect:
        return light.center + (s.x - 0.5) * light.u + (s.y - 0.5) * light.v;
    case AreaShape::disk: {
        const dvec2 d = concentric(2 * s.x - 1, 2 * s.y - 1);
        return light.center + d.x * light.u + d.y * light.v;
    }
    case AreaShape::line:
        return light.center + (s.x - 0.5) * light.u;
    }
    return light.center;
}

} // namespace

Light with_sample_count(const Light& light, int n) {
    Light l = light;
    if (light.type != LightType::area || n <= 0) return l;
    if (light.area_shape == AreaShape::line || light.pattern == SamplePattern::low_discrepancy) {
        l.samples_u = n;
        l.samples_v = 1;
        return l;
    }
    const GridSize g = grid_size(light, n);
    l.samples_u = g.nu;
    l.samples_v = g.nv;
    return l;
}

int area_light_sample_count(const Light& light, int override_count) {
    if (light.area_shape == AreaShape::line) return override_count > 0 ? override_count : std::max(light.samples_u, 1);
    if (light.pattern == SamplePattern::low_discrepancy)
        return override_count > 0 ? override_count : std::max(light.samples_u, 1) * std::max(light.samples_v, 1);
    const GridSize g = grid_size(light, override_count);
    return g.nu * g.nv;
}

// Order: v-major rows of u (sample index j*nu + i); a line or low-discrepancy set in sequence.
std::vector<dvec3> area_light_samples(const Light& light, int override_count) {
    const int count = area_light_sample_count(light, override_count);
    std::vector<dvec3> samples;
    samples.reserve(size_t(count));
    if (light.pattern == SamplePattern::low_discrepancy) {
        // A line uses the sequence's first coordinate (a 1-D Kronecker sequence).
        for (int n = 0; n < count; ++n) samples.push_back(place(light, r2(n)));
        return samples;
    }
    if (light.area_shape == AreaShape::line) {
        for (int i = 0; i < count; ++i)
            samples.push_back(place(light, {axis_offset(i, count, light.pattern) + 0.5, 0.5}));
        return samples;
    }
    const GridSize g = grid_size(light, override_count);
    for (int j = 0; j < g.nv; ++j)
        for (int i = 0; i < g.nu; ++i)
            samples.push_back(
                place(light, {axis_offset(i, g.nu, light.pattern) + 0.5, axis_offset(j, g.nv, light.pattern) + 0.5}));
    return samples;
}

} // namespace glint
