// The lighting model in C++ (double precision): the reference twin of shaders/lighting.glsl.
// Same formulas, same guards, same order of decisions; see that file for the equations.
// tests/lighting_gpu_test.cpp evaluates both over many cases and holds them within 1e-4.
#pragma once

#include "model/punctual.h"

#include <glint/scene.h>

#include <vector>

namespace glint {

inline constexpr double kMinLightDistance = 1e-4; // = GLINT_MIN_LIGHT_DISTANCE

struct ShadeOptions {
    bool blinn = false;   // (N.H)^n instead of (R.V)^n
    bool specular = true; // false drops the specular term (textbook Gouraud)
};

double model_pow(double x, double n);
double spot_factor(const PunctualLight& light, double cd);
// Unit L from P toward the light (N when a positional light sits on P), as the model uses it.
dvec3 light_vector(const PunctualLight& light, dvec3 P, dvec3 N);
// Contribution I_l of one light at P with unit normal N and unit V toward the eye. `visibility`
// (shadows: 1 lit, 0 in shadow) scales the diffuse and specular terms, not the ambient one.
dvec3 light_contribution(const PunctualLight& light, const Material& m, dvec3 P, dvec3 N, dvec3 V, ShadeOptions options,
                         double visibility = 1.0);
// Ke + Ka * Ia_global.
dvec3 base_term(const Material& m, dvec3 global_ambient);
dvec3 view_vector(dvec3 P, dvec3 N, dvec3 eye, dvec3 view_dir, bool infinite_viewer);

// Shadows: the visibility in [0, 1] of light `index` (into ShadeContext::lights) at P, asked only
// where N.L > 0 (elsewhere the light adds its ambient term alone). Implementations: shadow maps
// (truth/shadow_emulation.h) and exact shadow rays (truth/ground_truth.cpp). Thread-safe.
class LightVisibility {
public:
    virtual ~LightVisibility() = default;
    virtual double operator()(size_t index, dvec3 P, dvec3 N, dvec3 L) const = 0;
};

// The whole model for one point, unclamped: base + sum of light contributions.
struct ShadeContext {
    const std::vector<PunctualLight>* lights = nullptr;
    dvec3 global_ambient{0};
    dvec3 eye{0};
    dvec3 view_dir{0, 0, 1}; // unit, toward the viewer (infinite viewer)
    bool infinite_viewer = false;
    ShadeOptions options;
    const LightVisibility* visibility = nullptr; // null: every light fully visible (no shadows)
};
dvec3 shade(const ShadeContext& ctx, const Material& m, dvec3 P, dvec3 N);

// The context a scene's render settings give: its camera, global ambient, viewer and specular
// model; the specular term is off only for Gouraud with gouraud_specular = false. `lights` must
// outlive the context.
ShadeContext shade_context(const Scene& scene, const std::vector<PunctualLight>& lights);

// The material a vertex sees: ka and kd multiplied by the vertex colour (glTF COLOR_0).
Material tinted(const Material& m, dvec3 tint);

} // namespace glint
