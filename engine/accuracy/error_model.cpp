#include "accuracy/error_model.h"

#include "model/lighting.h"
#include "model/punctual.h"
#include "scene/area_light.h"
#include "scene/camera.h"
#include "scene/tessellation_level.h"
#include "scene/world.h"
#include "truth/parallel.h"
#include "truth/raycast.h"
#include "truth/shadow_emulation.h"
#include "truth/shadow_rays.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace glint {

namespace {

dvec3 clamp01(dvec3 c) { return glm::clamp(c, dvec3(0.0), dvec3(1.0)); }
double mean_abs(dvec3 a, dvec3 b) {
    dvec3 d = glm::abs(a - b);
    return (d.x + d.y + d.z) / 3.0 * 255.0;
}

// Vulkan's standard sample positions for 4x MSAA (the spec's table), and the pixel centre.
constexpr double kCentre[1][2] = {{0.5, 0.5}};
constexpr double kMsaa4[4][2] = {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}};

// What the exact surface along one ray looks like with the scene's own point lights.
struct RaySample {
    Ray ray;
    uint32_t object = UINT32_MAX;
    double t = 0;
    dvec3 colour{0}; // unclamped; background when nothing is hit
    bool behind_done = false;
    dvec3 behind{0}; // what lies behind `object` (when its polygons miss the ray)
};

struct PixelSamples {
    std::vector<RaySample> render;  // at the render's sample positions
    dvec3 reference{0};             // the pixel with exact geometry and the same point lights
    std::vector<uint32_t> involved; // objects seen by any of the pixel's rays
};

} // namespace

ErrorModel predict_errors(const Scene& scene, int msaa, const ErrorModelOptions& opt) {
    auto t0 = std::chrono::steady_clock::now();
    ErrorModel model;
    model.msaa = msaa;
    const RenderSettings& r = scene.render;
    const int W = r.width, H = r.height;
    TruthSampler truth(scene, opt.truth);
    const std::vector<PunctualLight> lights = punctual_lights(scene.lights, r.area_samples);
    ShadeContext ctx = shade_context(scene, lights);
    ctx.options.specular = true;
    for (const Light& l : scene.lights) model.fixed_lights += l.type == LightType::area ? 0 : 1;
    // Shadows: the reference sees them exactly (shadow rays), the twin through the shadow maps the
    // scene's own world gives (truth/shadow_emulation.h; every option is read against the maps of
    // the scene as it is, not of the option's own tessellation).
    const bool shadows = scene_has_shadows(scene);
    ShadeContext twin_ctx = ctx;
    std::unique_ptr<WorldMesh> shadow_world;
    std::unique_ptr<ShadowEmulation> shadow_maps;
    if (shadows) {
        shadow_world = std::make_unique<WorldMesh>(build_world(scene));
        shadow_maps = std::make_unique<ShadowEmulation>(plan_frame_shadows(scene, lights, shadow_world->positions),
                                                        *shadow_world);
        twin_ctx.visibility = shadow_maps.get();
    }

    auto exact_colour = [&](const Ray& ray, const SurfaceHit& h) {
        bool back = glm::dot(h.geometric, ray.direction) > 0;
        dvec3 n = (r.two_sided && back) ? -h.normal : h.normal;
        ShadeContext c = ctx;
        ShadowRays rays(truth.exact(), scene, lights, h.geometric);
        if (shadows) c.visibility = &rays;
        return shade(c, tinted(scene.materials[h.material], h.tint), h.position, n);
    };
    auto trace = [&](double px, double py) {
        RaySample s;
        s.ray = pixel_ray(scene.camera, W, H, px, py);
        SurfaceHit h = truth.hit(s.ray);
        s.colour = r.background;
        if (h.hit()) {
            s.object = h.object;
            s.t = h.t;
            s.colour = exact_colour(s.ray, h);
        }
        return s;
    };

    // Stratified pixels: one per cell, at a deterministic jitter.
    const int G = std::max(1, int(std::ceil(std::sqrt(double(std::max(opt.pixels, 1))))));
    uint64_t state = 0x9E3779B97F4A7C15ull;
    auto next = [&] {
        uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
    };
    std::vector<std::pair<int, int>> cells;
    for (int cy = 0; cy < G; ++cy)
        for (int cx = 0; cx < G; ++cx) {
            int x0 = cx * W / G, x1 = std::max(x0 + 1, (cx + 1) * W / G);
            int y0 = cy * H / G, y1 = std::max(y0 + 1, (cy + 1) * H / G);
            int x = std::min(W - 1, x0 + int(next() * (x1 - x0)));
            int y = std::min(H - 1, y0 + int(next() * (y1 - y0)));
            cells.push_back({x, y});
        }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());

    // Per pixel: edge test (3x3 neighbourhood of centre rays), the render's rays, the reference.
    std::vector<SampledPixel> pixels(cells.size());
    std::vector<PixelSamples> rays(cells.size());
    std::vector<uint8_t> keep(cells.size(), 1);
    parallel_rows(int(cells.size()), opt.threads, [&](int i) {
        auto [x, y] = cells[size_t(i)];
        SampledPixel& p = pixels[size_t(i)];
        p.x = x;
        p.y = y;
        RaySample centre = trace(x + 0.5, y + 0.5);
        p.object = centre.object;
        for (int dy = -1; dy <= 1 && !p.edge; ++dy)
            for (int dx = -1; dx <= 1 && !p.edge; ++dx) {
                int xx = std::clamp(x + dx, 0, W - 1), yy = std::clamp(y + dy, 0, H - 1);
                if (xx == x && yy == y) continue;
                p.edge = truth.hit(pixel_ray(scene.camera, W, H, xx + 0.5, yy + 0.5)).object != centre.object;
            }
        if (p.edge && !opt.image_scope) {
            keep[size_t(i)] = 0;
            return;
        }
        PixelSamples& ps = rays[size_t(i)];
        if (p.edge && msaa == 4)
            for (const auto& o : kMsaa4) ps.render.push_back(trace(x + o[0], y + o[1]));
        else
            ps.render.push_back(centre);
        const int k = p.edge ? std::max(opt.coverage_samples, 1) : 1;
        dvec3 sum(0.0);
        for (int j = 0; j < k; ++j)
            for (int u = 0; u < k; ++u) {
                RaySample s = k == 1 ? centre : trace(x + (u + 0.5) / k, y + (j + 0.5) / k);
                sum += clamp01(s.colour);
                if (s.object != UINT32_MAX) ps.involved.push_back(s.object);
            }
        ps.reference = sum / double(k * k);
        for (const RaySample& s : ps.render)
            if (s.object != UINT32_MAX) ps.involved.push_back(s.object);
        std::sort(ps.involved.begin(), ps.involved.end());
        ps.involved.erase(std::unique(ps.involved.begin(), ps.involved.end()), ps.involved.end());
    });
    {
        std::vector<SampledPixel> kp;
        std::vector<PixelSamples> kr;
        for (size_t i = 0; i < cells.size(); ++i)
            if (keep[i]) {
                kp.push_back(pixels[i]);
                kr.push_back(std::move(rays[i]));
            }
        pixels.swap(kp);
        rays.swap(kr);
    }
    model.weight = pixels.empty() ? 0.0 : 1.0 / double(pixels.size());
    const double pixel_area = double(W) * double(H);

    // What lies behind object o along a ray (the exact scene past o's far side).
    auto behind = [&](RaySample& s, uint32_t o) {
        if (s.behind_done) return s.behind;
        s.behind_done = true;
        Ray ray = s.ray;
        s.behind = r.background;
        for (int step = 0; step < 16; ++step) {
            SurfaceHit h = truth.hit(ray);
            if (!h.hit()) break;
            if (h.object != o) {
                s.behind = exact_colour(s.ray, h);
                break;
            }
            ray.origin = h.position + ray.direction * (1e-7 * std::max(1.0, h.t));
        }
        return s.behind;
    };

    // Per object: each level's mesh, its twin colours per mode at the pixels it takes part in.
    for (size_t o = 0; o < scene.objects.size(); ++o) {
        ObjectErrors oe;
        const Object& object = scene.objects[o];
        oe.name = object.name.empty() ? "objects[" + std::to_string(o) + "]" : object.name;
        std::vector<size_t> mine;
        double seen = 0;
        for (size_t i = 0; i < pixels.size(); ++i) {
            if (std::binary_search(rays[i].involved.begin(), rays[i].involved.end(), uint32_t(o))) mine.push_back(i);
            if (pixels[i].object == o) seen += 1;
        }
        oe.pixels = seen * model.weight * pixel_area;
        const std::vector<int> levels = has_tessellation_level(object.shape) ? opt.levels : std::vector<int>{0};
        // Pixels near the object whose polygons may cover a render sample the truth gives to
        // something else: every sampled pixel whose rays pass near it (any level's polygons lie
        // within the shape's box; testing all involved-or-edge pixels is enough in practice).
        std::vector<size_t> near;
        for (size_t i = 0; i < pixels.size(); ++i)
            if (pixels[i].edge || std::binary_search(rays[i].involved.begin(), rays[i].involved.end(), uint32_t(o)))
                near.push_back(i);
        Scene one;
        one.materials = scene.materials;
        one.render = scene.render;
        for (int level : levels) {
            // Finer levels only add work once a level is past the object's own pixels (flat and
            // Gouraud then evaluate more points than Phong, Phong's facets are sub-pixel) or
            // every mode is already exact to 0.01/255 there.
            if (!oe.options.empty()) {
                const ObjectOption* last = &oe.options.back();
                bool exact = true;
                for (size_t k = oe.options.size() - 3; k < oe.options.size(); ++k)
                    exact = exact && oe.options[k].error < 0.01;
                if (exact || last[-1].points > std::max(oe.pixels, 64.0)) break;
            }
            one.objects = {object};
            one.objects[0].shape = retessellate(object.shape, level);
            WorldMesh w = build_world(one);
            if (w.triangle_count() == 0) continue;
            TriangleBvh bvh(w);
            std::vector<Shading> modes{Shading::flat, Shading::gouraud, Shading::phong};
            // Twin colour caches: Gouraud per vertex, flat per face.
            std::vector<dvec3> vertex_colour(w.positions.size());
            std::vector<uint8_t> vertex_done(w.positions.size(), 0);
            std::vector<dvec3> face_colour(w.face_count());
            std::vector<uint8_t> face_done(w.face_count(), 0);
            auto twin = [&](Shading mode, const Ray& ray, const Hit& h) {
                uint32_t t = h.triangle;
                uint32_t i0 = w.triangles[3 * t], i1 = w.triangles[3 * t + 1], i2 = w.triangles[3 * t + 2];
                double b0 = 1.0 - h.b1 - h.b2;
                dvec3 ng = glm::cross(w.positions[i1] - w.positions[i0], w.positions[i2] - w.positions[i0]);
                bool back = glm::dot(ng, ray.direction) > 0.0 && r.two_sided;
                auto shade_at = [&](uint32_t material, dvec3 tint, dvec3 p, dvec3 n) {
                    ShadeContext c = twin_ctx;
                    if (mode == Shading::gouraud) c.options.specular = r.gouraud_specular;
                    return shade(c, tinted(scene.materials[material], tint), p, back ? -n : n);
                };
                if (mode == Shading::flat) {
                    uint32_t f = w.triangle_faces[t];
                    if (!face_done[f]) {
                        dvec3 tint(0.0);
                        for (uint32_t k = w.face_offsets[f]; k < w.face_offsets[f + 1]; ++k)
                            tint += w.tints[w.face_indices[k]];
                        tint /= double(w.face_offsets[f + 1] - w.face_offsets[f]);
                        face_colour[f] = shade_at(w.face_materials[f], tint, w.face_centroids[f], w.face_normals[f]);
                        face_done[f] = 1;
                    }
                    return face_colour[f];
                }
                if (mode == Shading::gouraud) {
                    for (uint32_t v : {i0, i1, i2})
                        if (!vertex_done[v]) {
                            vertex_colour[v] = shade_at(w.materials[v], w.tints[v], w.positions[v], w.normals[v]);
                            if (r.clamp_vertex_colors) vertex_colour[v] = clamp01(vertex_colour[v]);
                            vertex_done[v] = 1;
                        }
                    return b0 * vertex_colour[i0] + h.b1 * vertex_colour[i1] + h.b2 * vertex_colour[i2];
                }
                dvec3 p = b0 * w.positions[i0] + h.b1 * w.positions[i1] + h.b2 * w.positions[i2];
                dvec3 n = b0 * w.normals[i0] + h.b1 * w.normals[i1] + h.b2 * w.normals[i2];
                double len = glm::length(n);
                n = len > 1e-20 ? n / len : glm::normalize(ng);
                dvec3 tint = b0 * w.tints[i0] + h.b1 * w.tints[i1] + h.b2 * w.tints[i2];
                return shade_at(w.materials[i0], tint, p, n);
            };
            // The polygons' hits at the render's rays, once per level.
            std::vector<std::vector<Hit>> hits(near.size());
            for (size_t q = 0; q < near.size(); ++q)
                for (const RaySample& s : rays[near[q]].render) hits[q].push_back(bvh.intersect(s.ray));
            for (Shading mode : modes) {
                double sum = 0;
                for (size_t q = 0; q < near.size(); ++q) {
                    PixelSamples& ps = rays[near[q]];
                    bool involved = std::binary_search(ps.involved.begin(), ps.involved.end(), uint32_t(o));
                    bool covers = false;
                    for (const Hit& h : hits[q]) covers = covers || h.hit();
                    if (!involved && !covers) continue;
                    dvec3 render(0.0);
                    for (size_t k = 0; k < ps.render.size(); ++k) {
                        RaySample& s = ps.render[k];
                        const Hit& h = hits[q][k];
                        dvec3 c;
                        if (h.hit() && (s.object == o || s.object == UINT32_MAX || h.t < s.t))
                            c = twin(mode, s.ray, h);
                        else if (s.object == o)
                            c = behind(s, uint32_t(o));
                        else
                            c = s.colour;
                        render += clamp01(c);
                    }
                    render /= double(ps.render.size());
                    sum += mean_abs(render, ps.reference);
                }
                ObjectOption opt_o;
                opt_o.shading = mode;
                opt_o.level = level;
                opt_o.error = sum * model.weight;
                opt_o.points = mode == Shading::flat      ? double(w.face_count())
                               : mode == Shading::gouraud ? double(w.positions.size())
                                                          : oe.pixels;
                opt_o.triangles = double(w.triangle_count());
                oe.options.push_back(opt_o);
            }
        }
        model.objects.push_back(std::move(oe));
    }

    // Per area light: the N-point sum against the integral at the sampled surface points.
    for (size_t k = 0; k < truth.area_count(); ++k) {
        LightErrors le;
        le.light = truth.area_light(k);
        const Light& light = scene.lights[le.light];
        std::vector<SurfaceHit> surface(pixels.size());
        std::vector<dvec3> integral(pixels.size(), dvec3(0.0));
        parallel_rows(int(pixels.size()), opt.threads, [&](int i) {
            const SampledPixel& p = pixels[size_t(i)];
            Ray ray = pixel_ray(scene.camera, W, H, p.x + 0.5, p.y + 0.5);
            surface[size_t(i)] = truth.hit(ray);
            if (surface[size_t(i)].hit()) integral[size_t(i)] = truth.area_integral(k, ray, surface[size_t(i)]);
        });
        for (int n : opt.light_samples) {
            std::vector<PunctualLight> pts = punctual_lights({with_sample_count(light, n)});
            double sum = 0;
            for (size_t i = 0; i < pixels.size(); ++i) {
                const SurfaceHit& h = surface[i];
                if (!h.hit()) continue;
                Ray ray = pixel_ray(scene.camera, W, H, pixels[i].x + 0.5, pixels[i].y + 0.5);
                bool back = glm::dot(h.geometric, ray.direction) > 0;
                dvec3 nrm = (r.two_sided && back) ? -h.normal : h.normal;
                Material m = tinted(scene.materials[h.material], h.tint);
                dvec3 V = view_vector(h.position, nrm, ctx.eye, ctx.view_dir, ctx.infinite_viewer);
                dvec3 c(0.0);
                // Shadows: each sample's own hard shadow, exactly (the N copies against the soft one).
                const bool casts = casts_shadows(scene, light);
                for (const PunctualLight& pl : pts) {
                    const bool faces = glm::dot(nrm, light_vector(pl, h.position, nrm)) > 0.0;
                    const bool hidden = casts && faces && !light_reaches(truth.exact(), pl, h.position, h.geometric);
                    c += light_contribution(pl, m, h.position, nrm, V, ctx.options, hidden ? 0.0 : 1.0);
                }
                sum += mean_abs(c, integral[i]);
            }
            le.options.push_back({area_light_sample_count(light, n), sum * model.weight});
        }
        model.lights.push_back(std::move(le));
    }
    model.samples = std::move(pixels);
    model.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return model;
}

std::vector<dvec3> sampled_truth(const Scene& scene, const ErrorModel& model, const ErrorModelOptions& opt) {
    TruthSampler truth(scene, opt.truth);
    std::vector<dvec3> out(model.samples.size());
    parallel_rows(int(out.size()), opt.threads, [&](int i) {
        const SampledPixel& p = model.samples[size_t(i)];
        uint32_t o;
        out[size_t(i)] = truth.pixel(p.x, p.y, p.edge && opt.image_scope ? opt.coverage_samples : 1, &o);
    });
    return out;
}

double sampled_error(const ImageF& image, const ErrorModel& model, const std::vector<dvec3>& truth,
                     std::vector<double>* per_object) {
    if (per_object) per_object->assign(model.objects.size(), 0.0);
    double sum = 0;
    for (size_t i = 0; i < model.samples.size(); ++i) {
        const SampledPixel& p = model.samples[i];
        const float* px = image.at(p.x, p.y);
        double e = mean_abs(dvec3(px[0], px[1], px[2]), truth[i]) * model.weight;
        sum += e;
        if (per_object && p.object < per_object->size()) (*per_object)[p.object] += e;
    }
    return sum;
}

} // namespace glint
