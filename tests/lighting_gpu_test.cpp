// The GLSL lighting model (shaders/lighting.glsl), run in a compute shader on the device, against
// the C++ double-precision reference (engine/model/lighting.cpp) over seeded random cases and the
// edges where the model is most fragile.
#include "compute_harness.h"
#include "model/lighting.h"
#include "render/frame_data.h"
#include "test_util.h"

#include <glint_spirv/lighting_test_comp.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

namespace glint {
namespace {

using test::Rng;

// Mirrors `struct Case` in shaders/lighting_test.comp.glsl (std430, vec4s only).
struct GpuCase {
    gpu::GlintLight light;
    gpu::GlintMaterial material;
    gpu::vec4 position; // w = kind
    gpu::vec4 normal;   // w = blinn
    gpu::vec4 view;     // xyz eye or view dir; w = specular | infinite << 1
};
static_assert(sizeof(GpuCase) == 240);

struct Case {
    PunctualLight light;
    Material material;
    dvec3 P, N, eye_or_dir;
    bool blinn = false, specular = true, infinite = false;
    double visibility = 1.0; // < 1: in a (partial) shadow; scales diffuse and specular only
    const char* kind = "random";
    // Near a discontinuity of the model (spot cone edge, N.L = 0 for the specular gate), where
    // float and double may take different branches: either side's value is accepted.
    bool near_cone_edge = false, near_horizon = false;
};

// Float-rounded copies: the reference sees exactly the inputs the GPU sees.
double f(double v) { return double(float(v)); }
dvec3 f(dvec3 v) { return dvec3(f(v.x), f(v.y), f(v.z)); }

dvec3 random_unit(Rng& rng) {
    for (;;) {
        dvec3 v(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        double l = glm::length(v);
        if (l > 0.1 && l <= 1.0) return v / l;
    }
}
dvec3 random_color(Rng& rng) { return dvec3(rng.uniform(), rng.uniform(), rng.uniform()); }

// Makes a case's inputs exactly representable in float, recomputing derived light fields the way
// pack_light does, then the reference uses the float values.
void round_to_float(Case& c) {
    c.P = f(c.P);
    c.N = f(glm::normalize(c.N));
    c.eye_or_dir = f(c.eye_or_dir);
    PunctualLight& l = c.light;
    l.position = f(l.position);
    l.direction = f(glm::normalize(l.direction));
    l.ambient = f(l.ambient);
    l.diffuse = f(l.diffuse);
    l.specular = f(l.specular);
    l.attenuation = f(l.attenuation);
    l.range = f(l.range);
    l.cos_cutoff = f(l.cos_cutoff);
    l.exponent = f(l.exponent);
    l.smooth_scale = f(l.smooth_scale);
    l.smooth_offset = f(l.smooth_offset);
    Material& m = c.material;
    m.ka = f(m.ka);
    m.kd = f(m.kd);
    m.ks = f(m.ks);
    m.shininess = f(m.shininess);
}

PunctualLight random_light(Rng& rng, int kind) {
    PunctualLight l;
    l.ambient = random_color(rng) * 0.3;
    l.diffuse = random_color(rng);
    l.specular = random_color(rng);
    l.direction = random_unit(rng);
    l.position = random_unit(rng) * rng.uniform(0.3, 8.0);
    l.attenuation = dvec3(rng.uniform(0.2, 1.0), rng.uniform(0, 0.5), rng.uniform(0, 0.2));
    switch (kind) {
    case 0:
        l.kind = PunctualKind::directional;
        break;
    case 1:
        l.kind = PunctualKind::point;
        break;
    case 2: // point with a glTF range window
        l.kind = PunctualKind::point;
        l.attenuation = dvec3(0, 0, 1);
        l.range = rng.uniform(1.0, 10.0);
        break;
    case 3: { // GL spot
        l.kind = PunctualKind::spot;
        l.cos_cutoff = std::cos(rng.uniform(2.0, 90.0) * std::numbers::pi / 180);
        l.exponent = rng.uniform() < 0.2 ? 0.0 : rng.uniform(0, 128);
        break;
    }
    default: { // smooth (KHR_lights_punctual) spot
        l.kind = PunctualKind::spot;
        l.spot_form = SpotForm::smooth;
        double inner = rng.uniform(5, 60), outer = inner + rng.uniform(5, 25);
        double co = std::cos(outer * std::numbers::pi / 180), ci = std::cos(inner * std::numbers::pi / 180);
        l.smooth_scale = 1.0 / std::max(0.001, ci - co);
        l.smooth_offset = -co * l.smooth_scale;
        break;
    }
    }
    return l;
}

Case random_case(Rng& rng) {
    Case c;
    c.light = random_light(rng, int(rng.next() % 5));
    // Spot lights aim roughly at the point so that cones are hit as often as missed.
    c.P = dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (c.light.kind == PunctualKind::spot)
        c.light.direction = glm::normalize(glm::normalize(c.P - c.light.position) + 0.6 * random_unit(rng));
    c.N = random_unit(rng);
    c.material.ka = random_color(rng);
    c.material.kd = random_color(rng);
    c.material.ks = random_color(rng);
    c.material.shininess = rng.uniform() < 0.1 ? 0.0 : rng.uniform(1, 200);
    c.blinn = rng.next() & 1;
    c.infinite = rng.next() & 1;
    c.specular = (rng.next() % 8) != 0;
    c.eye_or_dir = c.infinite ? random_unit(rng) : random_unit(rng) * rng.uniform(1.0, 10.0);
    if (rng.uniform() < 0.3) {
        c.visibility = f(rng.uniform() < 0.3 ? 0.0 : rng.uniform());
        c.kind = "shadowed";
    }
    return c;
}

// Cases at the edges named by the issue: N.L ~ 0, grazing, spot boundary, n = 0, n = 1000, D -> 0.
std::vector<Case> edge_cases(Rng& rng, int per_kind) {
    std::vector<Case> out;
    for (int i = 0; i < per_kind; ++i) {
        { // N.L ~ 0: the light exactly or almost in the tangent plane
            Case c = random_case(rng);
            c.light.kind = PunctualKind::point;
            dvec3 t = glm::normalize(glm::cross(c.N, random_unit(rng)));
            double tilt = (i % 3 == 0) ? 0.0 : rng.uniform(-1e-3, 1e-3);
            c.light.position = c.P + 3.0 * glm::normalize(t + tilt * c.N);
            c.kind = "n_dot_l_zero";
            out.push_back(c);
        }
        { // grazing: N.L small but clearly positive, with a view near the mirror direction
            Case c = random_case(rng);
            c.light.kind = PunctualKind::directional;
            dvec3 t = glm::normalize(glm::cross(c.N, random_unit(rng)));
            c.light.direction = -glm::normalize(t + rng.uniform(0.01, 0.05) * c.N);
            c.infinite = true;
            c.eye_or_dir = glm::normalize(glm::reflect(c.light.direction, c.N) + 0.01 * random_unit(rng));
            c.kind = "grazing";
            out.push_back(c);
        }
        { // spot boundary: the point on (or next to) the cutoff cone
            Case c = random_case(rng);
            c.light = random_light(rng, 3);
            double cutoff = rng.uniform(5, 80) * std::numbers::pi / 180;
            c.light.cos_cutoff = std::cos(cutoff);
            dvec3 axis = random_unit(rng);
            dvec3 side = glm::normalize(glm::cross(axis, random_unit(rng)));
            double a = cutoff + ((i % 2) ? 0.0 : rng.uniform(-2e-3, 2e-3));
            c.light.direction = axis;
            c.P = c.light.position + 2.0 * (std::cos(a) * axis + std::sin(a) * side);
            c.N = -axis;
            c.kind = "spot_edge";
            out.push_back(c);
        }
        { // shininess 0 and 1000
            Case c = random_case(rng);
            c.material.shininess = (i % 2) ? 0.0 : 1000.0;
            if (c.material.shininess == 1000.0 && c.light.kind == PunctualKind::directional) {
                // Near the highlight, where (R.V)^1000 is neither 0 nor 1.
                c.infinite = true;
                c.eye_or_dir = glm::normalize(glm::reflect(c.light.direction, c.N) + 0.02 * random_unit(rng));
            }
            c.kind = (i % 2) ? "shininess_0" : "shininess_1000";
            out.push_back(c);
        }
        { // D -> 0 with a = 0: the light next to or on the point
            Case c = random_case(rng);
            c.light.kind = (i % 2) ? PunctualKind::point : PunctualKind::spot;
            c.light.attenuation = dvec3(0, rng.uniform() < 0.5 ? 0.0 : 1.0, 1.0);
            double d = (i % 3 == 0) ? 0.0 : rng.uniform(1e-7, 5e-5); // below GLINT_MIN_LIGHT_DISTANCE
            c.light.position = c.P + d * random_unit(rng);
            c.kind = "distance_zero";
            out.push_back(c);
        }
    }
    return out;
}

GpuCase pack(const Case& c) {
    GpuCase g{};
    g.light = pack_light(c.light);
    g.material = pack_material(c.material);
    g.material.ka.w = float(c.visibility); // the harness's visibility (ka.a is otherwise unused)
    g.position = gpu::vec4(float(c.P.x), float(c.P.y), float(c.P.z), float(uint32_t(c.light.kind)));
    g.normal = gpu::vec4(float(c.N.x), float(c.N.y), float(c.N.z), c.blinn ? 1.0f : 0.0f);
    g.view = gpu::vec4(float(c.eye_or_dir.x), float(c.eye_or_dir.y), float(c.eye_or_dir.z),
                       float((c.specular ? 1 : 0) | (c.infinite ? 2 : 0)));
    return g;
}

dvec3 reference(const Case& c, bool specular) {
    dvec3 V = view_vector(c.P, c.N, c.eye_or_dir, c.eye_or_dir, c.infinite);
    return light_contribution(c.light, c.material, c.P, c.N, V, {c.blinn, specular}, c.visibility);
}

// Runs the compute harness over `cases` and returns one rgb result per case.
std::vector<gpu::vec4> run_on_gpu(const std::vector<GpuCase>& cases) {
    return test::run_compute(lighting_test_comp_spv, lighting_test_comp_spv_size, cases.data(),
                             cases.size() * sizeof(GpuCase), uint32_t(cases.size()));
}

// |gpu - ref| <= 1e-4 * max(1, |ref|): absolute for colours in [0,1], relative for the huge
// values an unclamped light at D -> 0 produces (1/(c*Dmin^2) = 1e8 cannot be absolute in float).
bool close(dvec3 ref, gpu::vec4 got, double* err) {
    double worst = 0;
    for (int k = 0; k < 3; ++k) {
        double e = std::abs(double(got[k]) - ref[k]) / std::max(1.0, std::abs(ref[k]));
        if (!std::isfinite(double(got[k]))) e = INFINITY;
        worst = std::max(worst, e);
    }
    *err = worst;
    return worst <= 1e-4;
}

TEST(LightingGpu, GlslMatchesCppReferenceOnRandomAndEdgeCases) {
    Rng rng(20261213);
    std::vector<Case> cases;
    for (int i = 0; i < 10000; ++i) cases.push_back(random_case(rng));
    for (const Case& c : edge_cases(rng, 400)) cases.push_back(c);
    for (Case& c : cases) {
        round_to_float(c);
        if (c.light.kind != PunctualKind::directional) {
            dvec3 L = glm::normalize(c.light.position - c.P);
            c.near_horizon = std::abs(glm::dot(c.N, L)) < 1e-4;
            if (c.light.kind == PunctualKind::spot && c.light.spot_form == SpotForm::gl)
                c.near_cone_edge = std::abs(glm::dot(-L, c.light.direction) - c.light.cos_cutoff) < 1e-5;
        } else {
            c.near_horizon = std::abs(glm::dot(c.N, -c.light.direction)) < 1e-4;
        }
    }
    std::vector<GpuCase> packed;
    for (const Case& c : cases) packed.push_back(pack(c));
    std::vector<gpu::vec4> got = run_on_gpu(packed);
    ASSERT_EQ(got.size(), cases.size());

    int failures = 0, accepted_other_side = 0;
    std::map<std::string, double> worst_by_kind;
    for (size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        double err = 0;
        bool ok = close(reference(c, c.specular), got[i], &err);
        if (!ok && c.near_horizon && c.specular) {
            // The specular gate N.L > 0 may fall either way in float: try the light nudged to
            // each side of the tangent plane (the continuous terms move by ~1e-6).
            for (double side : {-1.0, 1.0}) {
                Case other = c;
                if (c.light.kind == PunctualKind::directional)
                    other.light.direction = glm::normalize(c.light.direction - side * 2e-6 * c.N);
                else
                    other.light.position = c.light.position + side * 2e-6 * glm::length(c.light.position - c.P) * c.N;
                double e2;
                if (close(reference(other, true), got[i], &e2)) {
                    ok = true, err = e2, ++accepted_other_side;
                    break;
                }
            }
        }
        if (!ok && c.near_cone_edge) {
            Case other = c;
            other.light.cos_cutoff =
                c.light.cos_cutoff +
                (glm::dot(-glm::normalize(c.light.position - c.P), c.light.direction) >= c.light.cos_cutoff ? 1e-4
                                                                                                            : -1e-4);
            double e2;
            if (close(reference(other, c.specular), got[i], &e2)) ok = true, err = e2, ++accepted_other_side;
        }
        worst_by_kind[c.kind] = std::max(worst_by_kind[c.kind], err);
        if (!ok && ++failures <= 10) {
            dvec3 r = reference(c, c.specular);
            ADD_FAILURE() << "case " << i << " (" << c.kind << ", kind " << int(c.light.kind) << ", blinn " << c.blinn
                          << ", infinite " << c.infinite << ", n " << c.material.shininess << "): ref (" << r.x << ", "
                          << r.y << ", " << r.z << ") gpu (" << got[i].x << ", " << got[i].y << ", " << got[i].z
                          << ") err " << err;
        }
    }
    EXPECT_EQ(failures, 0);
    for (auto& [kind, e] : worst_by_kind) std::printf("  worst error %-16s %.3g\n", kind.c_str(), e);
    std::printf("  %zu cases, %d matched the other side of a discontinuity\n", cases.size(), accepted_other_side);
}

TEST(LightingGpu, NoNanOrInfForExtremeLegalInputs) {
    Rng rng(7);
    std::vector<Case> cases = edge_cases(rng, 200);
    for (Case& c : cases) round_to_float(c);
    std::vector<GpuCase> packed;
    for (const Case& c : cases) packed.push_back(pack(c));
    // The light exactly on the point and the eye exactly on the point.
    Case on = cases[0];
    on.light.kind = PunctualKind::point;
    on.light.attenuation = dvec3(0, 0, 1);
    on.light.position = on.P;
    on.infinite = false;
    on.eye_or_dir = on.P;
    packed.push_back(pack(on));
    std::vector<gpu::vec4> got = run_on_gpu(packed);
    ASSERT_EQ(got.size(), packed.size());
    for (size_t i = 0; i < got.size(); ++i)
        for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(got[i][k])) << "case " << i;
}

} // namespace
} // namespace glint
