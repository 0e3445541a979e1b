// The CPU twin of the Vulkan pipeline variants: the same world mesh, pixel centres and lighting
// model, in double precision, with each shading mode's own rule:
// - phong: position and normal interpolated at the pixel (perspective-correct), lit there;
// - gouraud: the model evaluated at the triangle's vertices, colours interpolated;
// - flat: the polygon's one evaluation (centroid and face normal, or the provoking vertex).
// Tests hold the GPU images against it; it says what the GPU should have drawn, not what is true
// (the ground truth with exact surfaces is truth/ground_truth.h).
#pragma once

#include "scene/world.h"

#include <glint/image.h>
#include <glint/scene.h>

#include <vector>

namespace glint {

struct PipelineReference {
    ImageF image;                   // surfaces through display_color, like the GPU's clamped output
    std::vector<uint32_t> triangle; // per pixel: hit triangle, UINT32_MAX for background
};

PipelineReference render_pipeline_reference(const Scene& scene, const WorldMesh& world, int threads = 0);

// True where a pixel's 3x3 neighbourhood sees more than one polygon face or the background: such
// pixels differ between rasteriser and ray caster by coverage, not by shading, so tests skip them.
std::vector<uint8_t> face_edge_mask(const PipelineReference& ref, const WorldMesh& world);

} // namespace glint
