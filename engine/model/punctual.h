// The scene's lights as the model evaluates them: punctual lights only. Area lights become their
// point samples, each carrying 1/N of the light's colours; a GL spot with cutoff 180 is a point
// light. The list is sorted directional, point, spot: the order the shaders' loops expect.
// Both the Vulkan renderer and the CPU renderers build their lights with this one function.
#pragma once

#include <glint/scene.h>

#include <vector>

namespace glint {

enum class PunctualKind : uint32_t { directional = 0, point = 1, spot = 2 }; // = GLINT_LIGHT_*

struct PunctualLight {
    PunctualKind kind = PunctualKind::point;
    dvec3 position{0};
    dvec3 direction{0, -1, 0}; // unit; the way the light travels
    dvec3 ambient{0}, diffuse{1}, specular{1};
    dvec3 attenuation{1, 0, 0};
    double range = 0;
    SpotForm spot_form = SpotForm::gl;
    double cos_cutoff = -2; // GL form; < -1.5 means no cone
    double exponent = 0;
    double smooth_scale = 1; // smooth form: t = clamp(cd*scale + offset, 0, 1), factor t^2
    double smooth_offset = 0;
    uint32_t source = 0; // index of the scene light it comes from (an area light gives several)
};

struct PunctualCounts {
    uint32_t directional = 0, point = 0, spot = 0;
    uint32_t total() const { return directional + point + spot; }
};

// area_override > 0 replaces each area light's sample count (RenderSettings::area_samples).
std::vector<PunctualLight> punctual_lights(const std::vector<Light>& lights, int area_override = 0);
PunctualCounts count_kinds(const std::vector<PunctualLight>& lights);

} // namespace glint
