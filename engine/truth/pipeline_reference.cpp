#include "truth/pipeline_reference.h"

#include "model/lighting.h"
#include "model/texturing.h"
#include "model/tone_map.h"
#include "scene/camera.h"
#include "truth/parallel.h"
#include "truth/raycast.h"
#include "truth/shadow_emulation.h"

#include <algorithm>
#include <memory>

namespace glint {

namespace {

dvec3 clamp01(dvec3 c) { return glm::clamp(c, dvec3(0.0), dvec3(1.0)); }

} // namespace

PipelineReference render_pipeline_reference(const Scene& scene, const WorldMesh& w, int threads) {
    const RenderSettings& r = scene.render;
    std::vector<PunctualLight> lights = punctual_lights(scene.lights, r.area_samples);
    ShadeContext ctx = shade_context(scene, lights);
    // Gouraud objects may drop the specular term (gouraud_specular); the others keep it.
    ShadeContext gouraud_ctx = ctx;
    gouraud_ctx.options.specular = r.gouraud_specular;
    ctx.options.specular = true;
    // Shadows: the same layers as the GPU's frame (model/shadow_maps.h), read the GPU's way at the
    // points each mode lights (flat: its lit point; Gouraud: each vertex; Phong: each pixel).
    std::unique_ptr<ShadowEmulation> shadows;
    if (scene_has_shadows(scene)) {
        shadows = std::make_unique<ShadowEmulation>(plan_frame_shadows(scene, lights, w.positions), w);
        ctx.visibility = gouraud_ctx.visibility = shadows.get();
    }
    // Each object's own shading, or the scene's.
    std::vector<Shading> face_shading(w.face_count());
    bool any[3] = {false, false, false};
    for (size_t f = 0; f < w.face_count(); ++f) {
        face_shading[f] = shading_of(scene, scene.objects[w.face_objects[f]]);
        any[int(face_shading[f])] = true;
    }
    std::vector<uint8_t> gouraud_vertex(w.positions.size(), 0);
    for (size_t t = 0; t < w.triangle_count(); ++t)
        if (face_shading[w.triangle_faces[t]] == Shading::gouraud)
            for (int k = 0; k < 3; ++k) gouraud_vertex[w.triangles[3 * t + k]] = 1;

    auto material_at = [&](uint32_t material, dvec3 tint) { return tinted(scene.materials[material], tint); };
    // Surface inputs (textures, masks, sides: model/texturing.h), as the SURFACE variants have them.
    const bool surface = std::any_of(scene.materials.begin(), scene.materials.end(), [](const Material& m) {
        return material_has_surface_inputs(m) || m.double_sided;
    });
    auto two_sided = [&](uint32_t material) { return back_face(r, scene.materials[material]) == BackFace::flipped; };
    // The vertex-lit modes of a surface scene light two parts of the material (as
    // shaders/surface_color.glsl): ka and kd terms (`lit`, which a texel multiplies), and specular.
    auto lit_part = [](Material m) {
        m.ks = dvec3(0.0);
        m.ke = dvec3(0.0);
        return m;
    };
    auto spec_part = [](Material m) {
        m.ka = m.kd = m.ke = dvec3(0.0);
        return m;
    };

    // Gouraud: per-vertex colours, front and back, computed once (as the vertex shader does).
    // Surface scenes: the lit part here, the specular part in vertex_spec_*.
    std::vector<dvec3> vertex_front, vertex_back, vertex_spec_front, vertex_spec_back;
    if (any[int(Shading::gouraud)]) {
        vertex_front.resize(w.positions.size());
        vertex_back.resize(w.positions.size());
        vertex_spec_front.resize(surface ? w.positions.size() : 0);
        vertex_spec_back.resize(surface ? w.positions.size() : 0);
        for (size_t i = 0; i < w.positions.size(); ++i) {
            if (!gouraud_vertex[i]) continue;
            Material m = material_at(w.materials[i], w.tints[i]);
            const bool two = two_sided(w.materials[i]);
            auto vertex_colour = [&](const Material& mm, dvec3 n) {
                dvec3 c = shade(gouraud_ctx, mm, w.positions[i], n);
                return r.clamp_vertex_colors ? clamp01(c) : c;
            };
            if (surface) {
                vertex_spec_front[i] = vertex_colour(spec_part(m), w.normals[i]);
                vertex_spec_back[i] = two ? vertex_colour(spec_part(m), -w.normals[i]) : vertex_spec_front[i];
                m = lit_part(m);
            }
            vertex_front[i] = vertex_colour(m, w.normals[i]);
            vertex_back[i] = two ? vertex_colour(m, -w.normals[i]) : vertex_front[i];
        }
    }
    // Flat: one colour per triangle's polygon (per triangle for the provoking convention).
    std::vector<dvec3> flat_front, flat_back, flat_spec_front, flat_spec_back;
    if (any[int(Shading::flat)]) {
        bool provoking = r.flat_convention == FlatConvention::provoking;
        flat_front.resize(w.triangle_count());
        flat_back.resize(w.triangle_count());
        flat_spec_front.resize(surface ? w.triangle_count() : 0);
        flat_spec_back.resize(surface ? w.triangle_count() : 0);
        for (size_t t = 0; t < w.triangle_count(); ++t) {
            uint32_t f = w.triangle_faces[t];
            if (face_shading[f] != Shading::flat) continue;
            uint32_t pv = w.triangles[3 * t + 2];
            dvec3 tint = w.tints[pv];
            if (!provoking) {
                tint = dvec3(0.0);
                for (uint32_t i = w.face_offsets[f]; i < w.face_offsets[f + 1]; ++i) tint += w.tints[w.face_indices[i]];
                tint /= double(w.face_offsets[f + 1] - w.face_offsets[f]);
            }
            Material m = material_at(w.face_materials[f], tint);
            dvec3 p = provoking ? w.positions[pv] : w.face_centroids[f];
            dvec3 n = provoking ? w.normals[pv] : w.face_normals[f];
            const bool two = two_sided(w.face_materials[f]);
            if (surface) {
                flat_spec_front[t] = shade(ctx, spec_part(m), p, n);
                flat_spec_back[t] = two ? shade(ctx, spec_part(m), p, -n) : flat_spec_front[t];
                m = lit_part(m);
            }
            flat_front[t] = shade(ctx, m, p, n);
            flat_back[t] = two ? shade(ctx, m, p, -n) : flat_front[t];
        }
    }

    TriangleBvh bvh(w);
    PipelineReference out;
    out.image = ImageF(r.width, r.height);
    out.triangle.assign(size_t(r.width) * size_t(r.height), UINT32_MAX);
    parallel_rows(r.height, threads, [&](int y) {
        for (int x = 0; x < r.width; ++x) {
            Ray ray = pixel_ray(scene.camera, r.width, r.height, x + 0.5, y + 0.5);
            Hit h = bvh.intersect(ray, 0.0);
            dvec3 c = r.background;
            // Surface scenes: culled back faces and masked fragments are holes; the ray goes on.
            SurfaceTexels texels;
            for (; h.hit() && surface; h = bvh.intersect(ray, h.t)) {
                uint32_t t = h.triangle;
                uint32_t i0 = w.triangles[3 * t], i1 = w.triangles[3 * t + 1], i2 = w.triangles[3 * t + 2];
                double b0 = 1.0 - h.b1 - h.b2;
                dvec3 ng = glm::cross(w.positions[i1] - w.positions[i0], w.positions[i2] - w.positions[i0]);
                const Material& m = scene.materials[w.face_materials[w.triangle_faces[t]]];
                if (glm::dot(ng, ray.direction) > 0.0 && back_face(r, m) == BackFace::culled) continue;
                texels = surface_texels(scene, m, b0 * w.uv0[i0] + h.b1 * w.uv0[i1] + h.b2 * w.uv0[i2],
                                        b0 * w.uv1[i0] + h.b1 * w.uv1[i1] + h.b2 * w.uv1[i2]);
                if (!masked_out(m, texels.alpha)) break;
            }
            if (h.hit()) {
                uint32_t t = h.triangle;
                uint32_t i0 = w.triangles[3 * t], i1 = w.triangles[3 * t + 1], i2 = w.triangles[3 * t + 2];
                double b0 = 1.0 - h.b1 - h.b2;
                dvec3 ng = glm::cross(w.positions[i1] - w.positions[i0], w.positions[i2] - w.positions[i0]);
                bool back = glm::dot(ng, ray.direction) > 0.0;
                const uint32_t mi = w.face_materials[w.triangle_faces[t]];
                const bool flip = back && two_sided(mi);
                const Shading mode = face_shading[w.triangle_faces[t]];
                // lit * base texel + specular + ke * emissive texel (shaders/surface_color.glsl)
                auto modulate = [&](dvec3 lit, dvec3 spec) {
                    return lit * texels.base + spec + scene.materials[mi].ke * texels.emissive;
                };
                if (mode == Shading::flat) {
                    c = flip ? flat_back[t] : flat_front[t];
                    if (surface) c = modulate(c, flip ? flat_spec_back[t] : flat_spec_front[t]);
                } else if (mode == Shading::gouraud) {
                    const auto& vc = flip ? vertex_back : vertex_front;
                    c = b0 * vc[i0] + h.b1 * vc[i1] + h.b2 * vc[i2];
                    if (surface) {
                        const auto& vs = flip ? vertex_spec_back : vertex_spec_front;
                        c = modulate(c, b0 * vs[i0] + h.b1 * vs[i1] + h.b2 * vs[i2]);
                    }
                } else {
                    dvec3 p = b0 * w.positions[i0] + h.b1 * w.positions[i1] + h.b2 * w.positions[i2];
                    dvec3 n = b0 * w.normals[i0] + h.b1 * w.normals[i1] + h.b2 * w.normals[i2];
                    double len = glm::length(n);
                    dvec3 geometric = glm::normalize(ng);
                    n = len > 1e-20 ? n / len : (back ? -geometric : geometric);
                    if (flip) n = -n;
                    dvec3 tint = b0 * w.tints[i0] + h.b1 * w.tints[i1] + h.b2 * w.tints[i2];
                    Material m = material_at(w.materials[i0], tint);
                    if (surface) {
                        m.ka *= texels.base;
                        m.kd *= texels.base;
                        m.ke *= texels.emissive;
                    }
                    c = shade(ctx, m, p, n);
                }
                out.triangle[size_t(y) * r.width + x] = t;
            }
            // The fragment shaders' output transform on surfaces; the clear colour as it is.
            c = h.hit() ? display_color(c, r) : clamp01(c);
            float* px = out.image.at(x, y);
            px[0] = float(c.x);
            px[1] = float(c.y);
            px[2] = float(c.z);
            px[3] = 1.0f;
        }
    });
    return out;
}

std::vector<uint8_t> face_edge_mask(const PipelineReference& ref, const WorldMesh& w) {
    int width = ref.image.width, height = ref.image.height;
    std::vector<uint8_t> mask(size_t(width) * height, 0);
    auto face_at = [&](int x, int y) -> uint32_t {
        uint32_t t = ref.triangle[size_t(y) * width + x];
        return t == UINT32_MAX ? UINT32_MAX : w.triangle_faces[t];
    };
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            uint32_t f = face_at(x, y);
            bool edge = false;
            for (int dy = -1; dy <= 1 && !edge; ++dy)
                for (int dx = -1; dx <= 1 && !edge; ++dx) {
                    int xx = std::clamp(x + dx, 0, width - 1), yy = std::clamp(y + dy, 0, height - 1);
                    edge = face_at(xx, yy) != f;
                }
            mask[size_t(y) * width + x] = edge || f == UINT32_MAX;
        }
    return mask;
}

} // namespace glint
