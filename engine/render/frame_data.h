// Frame data: the Scene turned into the arrays the GPU reads (vertex streams, lights, materials,
// per-frame constants). Pure CPU, no Vulkan, so it can be tested and timed on its own.
#pragma once

#include "model/punctual.h"
#include "model/shadow_maps.h"
#include "render/gpu_types.h"
#include "render/variant_key.h"
#include "scene/world.h"

#include <glint/result.h>
#include <glint/scene.h>

#include <vector>

namespace glint {

// Objects may each have their own shading (Object::shading), so one frame holds up to three
// streams: the flat objects' polygons in their own vertex stream, and the Gouraud and Phong
// objects' triangles, which share one vertex stream (every world vertex) and differ only in the
// pipeline that draws them.
struct FrameData {
    std::vector<gpu::Vertex> vertices;          // gouraud / phong objects: every world vertex
    std::vector<uint32_t> gouraud_indices;      // triangles of the Gouraud objects, world order
    std::vector<uint32_t> phong_indices;        // triangles of the Phong objects, world order
    std::vector<uint8_t> phong_triangles;       // per world triangle: 1 when it is drawn by Phong
    std::vector<gpu::FlatVertex> flat_vertices; // flat objects: each polygon's own corners
    std::vector<uint32_t> flat_indices;         // flat objects: triangles, provoking (lit) vertex first
    std::vector<PunctualLight> punctual;        // directional, point, spot (see punctual.h)
    std::vector<gpu::GlintLight> lights;        // the same, packed
    std::vector<gpu::GlintMaterial> materials;
    std::vector<gpu::GlintSurface> surfaces; // one per material (forms.surface: read by the shaders)
    std::vector<gpu::VertexUv> uvs;          // parallel to vertices; empty without forms.surface
    std::vector<gpu::VertexUv> flat_uvs;     // parallel to flat_vertices; empty without forms.surface
    gpu::GlintFrame frame{};
    SceneForms forms;   // light counts and forms, vertex tints
    ShadowPlan shadows; // the shadow-map layers (empty: no light casts)
    uint32_t triangle_count = 0;

    bool draws(Shading s) const {
        return !(s == Shading::flat ? flat_indices : s == Shading::gouraud ? gouraud_indices : phong_indices).empty();
    }
};

gpu::GlintLight pack_light(const PunctualLight& light);
gpu::GlintMaterial pack_material(const Material& m);
gpu::GlintFrame pack_frame(const Scene& scene);
// The material's texture transforms and texcoord sets, alpha and sides.
gpu::GlintSurface pack_surface(const Material& m);
dmat4 view_projection(const Scene& scene); // world -> Vulkan clip space, in double (pack_frame's)

// Counts and forms (shade_scene.glsl's masks) of these packed lights, stored directional, point,
// spot; `tinted` as given.
SceneForms light_forms(const std::vector<gpu::GlintLight>& packed, const PunctualCounts& counts, bool tinted);

// Builds the arrays for each object's shading (shading_of). Fails (input error) when the scene has more lights
// of a kind than a variant key can count.
Result<FrameData> build_frame_data(const Scene& scene, const WorldMesh& world);

} // namespace glint
