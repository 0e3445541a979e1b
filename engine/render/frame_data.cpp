#include "render/frame_data.h"

#include "model/texturing.h"
#include "render/variant_key.h"
#include "scene/camera.h"

#include <algorithm>
#include <limits>

namespace glint {

namespace {

gpu::vec4 v4(dvec3 v, double w = 0.0) { return gpu::vec4(float(v.x), float(v.y), float(v.z), float(w)); }

void put3(float* out, dvec3 v) {
    out[0] = float(v.x);
    out[1] = float(v.y);
    out[2] = float(v.z);
}

} // namespace

gpu::GlintLight pack_light(const PunctualLight& l) {
    gpu::GlintLight g{};
    g.position = v4(l.position);
    g.direction = v4(l.direction);
    g.ambient = v4(l.ambient);
    g.diffuse = v4(l.diffuse);
    g.specular = v4(l.specular);
    g.attenuation = v4(l.attenuation, l.range);
    if (l.spot_form == SpotForm::smooth) {
        g.spot = gpu::vec4(-2.0f, 0.0f, float(l.smooth_scale), gpu::GLINT_SPOT_SMOOTH);
        g.spot2 = gpu::vec4(float(l.smooth_offset), -1, 0, 0);
    } else {
        g.spot = gpu::vec4(float(l.cos_cutoff), float(l.exponent), 0.0f, gpu::GLINT_SPOT_GL);
        g.spot2 = gpu::vec4(0.0f, -1.0f, 0.0f, 0.0f);
    }
    return g;
}

gpu::GlintMaterial pack_material(const Material& m) {
    gpu::GlintMaterial g{};
    g.ka = v4(m.ka);
    g.kd = v4(m.kd);
    g.ks = v4(m.ks);
    g.ke = v4(m.ke, m.shininess);
    return g;
}

gpu::GlintSurface pack_surface(const Material& m) {
    gpu::GlintSurface g{};
    auto rows = [](const std::optional<TextureRef>& ref, gpu::vec4* u, gpu::vec4* v) {
        UvTransform t = ref ? uv_transform(*ref) : UvTransform{};
        *u = v4(t.row_u);
        *v = v4(t.row_v, ref ? double(ref->texcoord) : 0.0);
    };
    rows(m.base_color_texture, &g.base_u, &g.base_v);
    rows(m.emissive_texture, &g.emissive_u, &g.emissive_v);
    const float sides = !m.double_sided   ? gpu::GLINT_SIDES_SCENE
                        : *m.double_sided ? gpu::GLINT_SIDES_TWO_SIDED
                                          : gpu::GLINT_SIDES_CULL;
    g.flags = gpu::vec4(float(m.alpha), m.alpha_mode == AlphaMode::mask ? float(m.alpha_cutoff) : -1.0f, sides, 0.0f);
    return g;
}

dmat4 view_projection(const Scene& scene) {
    double aspect = double(scene.render.width) / double(scene.render.height);
    return projection_matrix(scene.camera, aspect) * view_matrix(scene.camera);
}

gpu::GlintFrame pack_frame(const Scene& scene) {
    gpu::GlintFrame f{};
    f.view_proj = gpu::mat4(view_projection(scene));
    f.eye = v4(scene.camera.eye, 1.0);
    f.view_dir = v4(infinite_view_dir(scene.camera));
    f.global_ambient = v4(scene.global_ambient);
    const ShadowSettings& s = scene.render.shadows;
    f.shadow = gpu::vec4(float(s.bias), float(s.slope_bias), float(s.resolution), 0.0f);
    return f;
}

SceneForms light_forms(const std::vector<gpu::GlintLight>& packed, const PunctualCounts& counts, bool tinted) {
    SceneForms f;
    f.counts = counts;
    f.tinted = tinted;
    for (size_t i = 0; i < packed.size() && i < gpu::GLINT_SC_MASKED_LIGHTS; ++i) {
        // The same tests the shader makes on the packed light (glint_light in lighting.glsl).
        if (packed[i].attenuation.w > 0.0f) f.range_mask |= 1u << i;
        if (packed[i].spot.w == gpu::GLINT_SPOT_SMOOTH) f.smooth_mask |= 1u << i;
        if (packed[i].spot2.y >= 0.0f) f.shadow_mask |= 1u << i;
    }
    return f;
}

Result<FrameData> build_frame_data(const Scene& scene, const WorldMesh& w) {
    FrameData d;
    std::vector<PunctualLight> lights = punctual_lights(scene.lights, scene.render.area_samples);
    const PunctualCounts counts = count_kinds(lights);
    if (counts.directional > kMaxDirectionalLights || counts.point > kMaxPointLights || counts.spot > kMaxSpotLights)
        return input_error(scene.source.string() + ": lights: too many lights (at most " +
                           std::to_string(kMaxDirectionalLights) + " directional, " + std::to_string(kMaxPointLights) +
                           " point lights and area samples, " + std::to_string(kMaxSpotLights) + " spot)");
    // Shadows: the layers each casting light reads (model/shadow_maps.h), around every surface.
    d.shadows = plan_frame_shadows(scene, lights, w.positions);
    for (size_t i = 0; i < lights.size(); ++i) {
        gpu::GlintLight g = pack_light(lights[i]);
        if (i < d.shadows.casters.size() && d.shadows.casters[i].first_layer >= 0) {
            g.spot2.y = float(d.shadows.casters[i].first_layer);
            g.spot2.z = float(d.shadows.casters[i].layers);
        }
        d.lights.push_back(g);
    }
    d.forms = light_forms(d.lights, counts,
                          std::any_of(w.tints.begin(), w.tints.end(), [](dvec3 t) { return t != dvec3(1.0); }));
    d.punctual = std::move(lights);
    if (!d.shadows.empty()) d.forms.shadow_filter = uint32_t(scene.render.shadows.filter) + 1u;
    for (const Material& m : scene.materials) {
        d.materials.push_back(pack_material(m));
        d.surfaces.push_back(pack_surface(m));
    }
    // Per-fragment inputs only where a drawn material has them. Sides: when every drawn material
    // treats back faces alike (glTF files usually: all single-sided), that is pipeline state
    // (culling, or the two-sided constant) and the shaders stay as they are; only a mix needs
    // the per-fragment rule.
    bool sides[3] = {false, false, false}; // indexed by BackFace
    for (const Object& o : scene.objects) {
        const Material& m = scene.materials[o.material];
        d.forms.surface = d.forms.surface || material_has_surface_inputs(m);
        sides[int(back_face(scene.render, m))] = true;
    }
    const int kinds = int(sides[0]) + int(sides[1]) + int(sides[2]);
    if (kinds > 1)
        d.forms.surface = true;
    else if (kinds == 1) {
        d.forms.cull_back = sides[int(BackFace::culled)];
        d.forms.all_two_sided = sides[int(BackFace::flipped)];
    }
    const bool uvs = d.forms.surface;
    auto uv_of = [&](uint32_t v) {
        gpu::VertexUv u{};
        u.uv0[0] = float(w.uv0[v].x);
        u.uv0[1] = float(w.uv0[v].y);
        u.uv1[0] = float(w.uv1[v].x);
        u.uv1[1] = float(w.uv1[v].y);
        return u;
    };
    d.frame = pack_frame(scene);
    d.triangle_count = uint32_t(w.triangle_count());

    std::vector<Shading> face_shading(w.face_count());
    bool any_flat = false, any_smooth = false;
    for (size_t f = 0; f < w.face_count(); ++f) {
        face_shading[f] = shading_of(scene, scene.objects[w.face_objects[f]]);
        (face_shading[f] == Shading::flat ? any_flat : any_smooth) = true;
    }

    if (any_flat) {
        auto vertex = [&](uint32_t v, dvec3 normal, dvec3 tint, uint32_t material, dvec3 point, bool lit) {
            gpu::FlatVertex fv{};
            put3(fv.position, w.positions[v]);
            put3(fv.normal, normal);
            put3(fv.tint, tint);
            fv.material = material;
            put3(fv.light_point, point);
            fv.lit = lit ? 1u : 0u;
            d.flat_vertices.push_back(fv);
            if (uvs) d.flat_uvs.push_back(uv_of(v));
        };
        if (scene.render.flat_convention == FlatConvention::provoking) {
            // GL_FLAT on GL_TRIANGLES: each triangle is lit at its last vertex with that vertex's
            // own normal. The triangle is rotated (v2, v0, v1), which keeps its winding, so that
            // vertex is Vulkan's provoking (first) one.
            for (size_t t = 0; t < w.triangle_count(); ++t) {
                uint32_t f = w.triangle_faces[t], base = uint32_t(d.flat_vertices.size());
                if (face_shading[f] != Shading::flat) continue;
                uint32_t v0 = w.triangles[3 * t], v1 = w.triangles[3 * t + 1], pv = w.triangles[3 * t + 2];
                for (uint32_t v : {pv, v0, v1})
                    vertex(v, w.normals[pv], w.tints[pv], w.face_materials[f], w.positions[pv], v == pv);
                d.flat_indices.insert(d.flat_indices.end(), {base, base + 1, base + 2});
            }
        } else {
            // The lecture's rule: the polygon's centroid, face normal and mean tint, so every
            // corner carries the same inputs and the polygon gets one colour. Each triangle is
            // rotated (keeping its winding) to start at its lowest corner, and a corner is lit
            // only where it starts a triangle: a convex polygon's fan starts every triangle at
            // corner 0 and is evaluated once; an ear-clipped concave one at the few corners its
            // triangles start from, each evaluation on the same inputs (so the same colour).
            std::vector<uint8_t> lit;
            size_t t = 0;
            for (size_t f = 0; f < w.face_count(); ++f) {
                uint32_t first = w.face_offsets[f], n = w.face_offsets[f + 1] - first;
                const size_t t_begin = t;
                while (t < w.triangle_count() && w.triangle_faces[t] == f) ++t;
                if (n < 3 || face_shading[f] != Shading::flat) continue;
                dvec3 tint(0.0);
                for (uint32_t i = 0; i < n; ++i) tint += w.tints[w.face_indices[first + i]];
                tint /= double(n);
                lit.assign(n, 0);
                const uint32_t base = uint32_t(d.flat_vertices.size());
                for (size_t k = t_begin; k < t; ++k) {
                    const uint32_t* c = &w.triangle_corners[3 * k];
                    const int r = c[0] <= c[1] && c[0] <= c[2] ? 0 : c[1] <= c[2] ? 1 : 2;
                    lit[c[r]] = 1;
                    for (int j = 0; j < 3; ++j) d.flat_indices.push_back(base + c[(r + j) % 3]);
                }
                for (uint32_t i = 0; i < n; ++i)
                    vertex(w.face_indices[first + i], w.face_normals[f], tint, w.face_materials[f], w.face_centroids[f],
                           lit[i] != 0);
            }
        }
    }
    if (any_smooth) {
        d.vertices.resize(w.positions.size());
        for (size_t i = 0; i < w.positions.size(); ++i) {
            put3(d.vertices[i].position, w.positions[i]);
            put3(d.vertices[i].normal, w.normals[i]);
            put3(d.vertices[i].tint, w.tints[i]);
            d.vertices[i].material = w.materials[i];
        }
        if (uvs)
            for (size_t i = 0; i < w.positions.size(); ++i) d.uvs.push_back(uv_of(uint32_t(i)));
        d.phong_triangles.assign(w.triangle_count(), 0);
        for (size_t t = 0; t < w.triangle_count(); ++t) {
            const Shading s = face_shading[w.triangle_faces[t]];
            if (s == Shading::flat) continue;
            std::vector<uint32_t>& out = s == Shading::gouraud ? d.gouraud_indices : d.phong_indices;
            out.insert(out.end(), &w.triangles[3 * t], &w.triangles[3 * t] + 3);
            d.phong_triangles[t] = s == Shading::phong;
        }
    }
    return d;
}

} // namespace glint
