#include "truth/ground_truth.h"

#include "model/lighting.h"
#include "model/texturing.h"
#include "model/tone_map.h"
#include "scene/camera.h"
#include "truth/adaptive_quadrature.h"
#include "truth/exact_surfaces.h"
#include "truth/parallel.h"
#include "truth/quadrature.h"
#include "truth/shadow_rays.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>

namespace glint {

namespace {

struct AreaSource {
    PunctualLight base; // full colours; position varies over the area
    AreaShape shape;
    dvec3 center, u, v;
};

double max_abs_diff(dvec3 a, dvec3 b) {
    dvec3 d = glm::abs(a - b);
    return std::max(d.x, std::max(d.y, d.z));
}

// The mean over the light's area of the contribution of a point light there.
dvec3 integrate(const AreaSource& a, const Material& m, dvec3 P, dvec3 N, dvec3 V, ShadeOptions so,
                const TruthOptions& opt, std::atomic<size_t>& unconverged, int* order_used) {
    auto eval = [&](dvec3 y) {
        PunctualLight l = a.base;
        l.position = y;
        return light_contribution(l, m, P, N, V, so);
    };
    auto estimate = [&](int n) {
        const QuadratureRule& q = gauss_legendre(n);
        dvec3 sum(0.0);
        if (a.shape == AreaShape::line) {
            for (int i = 0; i < n; ++i) sum += q.weights[i] * eval(a.center + (q.nodes[i] - 0.5) * a.u);
            return sum;
        }
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                dvec3 y;
                double w = q.weights[i] * q.weights[j];
                if (a.shape == AreaShape::rect) {
                    y = a.center + (q.nodes[i] - 0.5) * a.u + (q.nodes[j] - 0.5) * a.v;
                } else { // disk: r = rho, area element 2 rho d(rho) d(phi)/(2 pi) on [0,1]^2
                    double rho = q.nodes[i], phi = 2 * std::numbers::pi * q.nodes[j];
                    y = a.center + rho * (std::cos(phi) * a.u + std::sin(phi) * a.v);
                    w *= 2 * rho;
                }
                sum += w * eval(y);
            }
        return sum;
    };
    int max_order = a.shape == AreaShape::line ? opt.max_order_1d : opt.max_order_2d;
    int n = 8;
    dvec3 prev = estimate(n);
    for (;;) {
        int next = n * 2;
        if (next > max_order) {
            unconverged.fetch_add(1);
            break;
        }
        dvec3 cur = estimate(next);
        n = next;
        bool done = max_abs_diff(cur, prev) < opt.tolerance;
        prev = cur;
        if (done) break;
    }
    *order_used = std::max(*order_used, n);
    return prev;
}

// The point of the light at parameters (s, t) in [0, 1]^2 (a line uses s), and the area element's
// weight there (disk: polar coordinates, as integrate() uses them).
dvec3 light_point(const AreaSource& a, double s, double t, double* weight) {
    *weight = 1.0;
    if (a.shape == AreaShape::line) return a.center + (s - 0.5) * a.u;
    if (a.shape == AreaShape::rect) return a.center + (s - 0.5) * a.u + (t - 0.5) * a.v;
    const double phi = 2 * std::numbers::pi * t;
    *weight = 2 * s;
    return a.center + s * (std::cos(phi) * a.u + std::sin(phi) * a.v);
}

} // namespace

struct TruthSampler::State {
    const Scene* scene = nullptr;
    TruthOptions opt;
    std::vector<PunctualLight> lights;
    std::vector<AreaSource> areas;
    std::vector<size_t> area_lights; // index in scene.lights of each of `areas`
    ShadeContext ctx;
    std::unique_ptr<ExactScene> exact;
    std::atomic<size_t> unconverged{0}, integrals{0};
    std::atomic<int> highest{0};
    std::atomic<size_t> shadow_integrals{0}, shadow_evaluations{0}, most_cells{0};
    bool shadows = false;            // scene_has_shadows
    std::vector<uint8_t> area_casts; // per `areas`: casts_shadows
};

TruthSampler::TruthSampler(const Scene& scene, const TruthOptions& opt) : s_(std::make_unique<State>()) {
    s_->scene = &scene;
    s_->opt = opt;
    std::vector<Light> punctual_only;
    std::vector<uint32_t> punctual_source; // index in scene.lights of each of punctual_only
    s_->shadows = scene_has_shadows(scene);
    for (const Light& l : scene.lights) {
        if (l.type != LightType::area) {
            punctual_only.push_back(l);
            punctual_source.push_back(uint32_t(&l - scene.lights.data()));
            continue;
        }
        s_->area_casts.push_back(casts_shadows(scene, l) ? 1 : 0);
        s_->area_lights.push_back(size_t(&l - scene.lights.data()));
        Light one = l;
        one.samples_u = one.samples_v = 1;
        one.pattern = SamplePattern::grid;
        std::vector<PunctualLight> p = punctual_lights({one});
        s_->areas.push_back({p.at(0), l.area_shape, l.center, l.u, l.v});
    }
    s_->lights = punctual_lights(punctual_only);
    for (PunctualLight& p : s_->lights) p.source = punctual_source.at(p.source); // into scene.lights
    for (int n = 8; n <= std::max(opt.max_order_1d, opt.max_order_2d); n *= 2) (void)gauss_legendre(n);
    // The truth evaluates the full model (with specular) whatever the shading mode under test.
    s_->ctx = shade_context(scene, s_->lights);
    s_->ctx.options.specular = true;
    s_->exact = std::make_unique<ExactScene>(scene, opt.teapot_tessellation);
}

TruthSampler::~TruthSampler() = default;

SurfaceHit TruthSampler::hit(const Ray& ray) const { return s_->exact->intersect(ray); }

// The shading normal and material at a hit, as the truth uses them.
static void surface_of(const Scene& scene, const Ray& ray, const SurfaceHit& h, dvec3* n, Material* m) {
    bool back = glm::dot(h.geometric, ray.direction) > 0;
    const Material& material = scene.materials[h.material];
    *n = h.normal;
    if (back && back_face(scene.render, material) == BackFace::flipped) *n = -*n;
    // Textures: the same texels as the renderers (model/texturing.h: level 0, the sampler's
    // magnification filter).
    *m = tinted(textured(scene, material, h.uv0, h.uv1), h.tint);
}

dvec3 TruthSampler::area_integral(size_t k, const Ray& ray, const SurfaceHit& h) const {
    dvec3 n;
    Material m;
    surface_of(*s_->scene, ray, h, &n, &m);
    const ShadeContext& ctx = s_->ctx;
    dvec3 V = view_vector(h.position, n, ctx.eye, ctx.view_dir, ctx.infinite_viewer);
    s_->integrals.fetch_add(1, std::memory_order_relaxed);
    const AreaSource& a = s_->areas.at(k);
    if (s_->area_casts.at(k)) {
        // Visibility inside the integral: adaptive cells, a shadow ray per point of the light
        // that faces the surface (elsewhere the point adds its ambient term alone).
        const dvec3 P = h.position;
        auto f = [&](double u, double v) {
            double w;
            PunctualLight l = a.base;
            l.position = light_point(a, u, v, &w);
            const bool faces = glm::dot(n, light_vector(l, P, n)) > 0.0;
            const double visible = faces && !light_reaches(*s_->exact, l, P, h.geometric) ? 0.0 : 1.0;
            return w * light_contribution(l, m, P, n, V, ctx.options, visible);
        };
        AdaptiveResult r = adaptive_integrate(a.shape == AreaShape::line ? 1 : 2, f, s_->opt.shadow_tolerance,
                                              s_->opt.max_shadow_cells);
        if (!r.converged) s_->unconverged.fetch_add(1);
        s_->shadow_integrals.fetch_add(1, std::memory_order_relaxed);
        s_->shadow_evaluations.fetch_add(r.evaluations, std::memory_order_relaxed);
        size_t most = s_->most_cells.load();
        while (r.cells > most && !s_->most_cells.compare_exchange_weak(most, r.cells)) {
        }
        return r.value;
    }
    int order = 0;
    dvec3 c = integrate(a, m, h.position, n, V, ctx.options, s_->opt, s_->unconverged, &order);
    int seen = s_->highest.load();
    while (order > seen && !s_->highest.compare_exchange_weak(seen, order)) {
    }
    return c;
}

const ExactScene& TruthSampler::exact() const { return *s_->exact; }
size_t TruthSampler::area_count() const { return s_->areas.size(); }
size_t TruthSampler::area_light(size_t k) const { return s_->area_lights.at(k); }

dvec3 TruthSampler::colour(const Ray& ray, uint32_t* object) const {
    const Scene& scene = *s_->scene;
    SurfaceHit h = s_->exact->intersect(ray);
    *object = UINT32_MAX;
    if (!h.hit()) return scene.render.background;
    dvec3 n;
    Material m;
    surface_of(scene, ray, h, &n, &m);
    ShadeContext ctx = s_->ctx;
    ShadowRays rays(*s_->exact, scene, s_->lights, h.geometric);
    if (s_->shadows) ctx.visibility = &rays;
    dvec3 c = shade(ctx, m, h.position, n);
    for (size_t k = 0; k < s_->areas.size(); ++k) c += area_integral(k, ray, h);
    *object = h.object;
    return c;
}

dvec3 TruthSampler::pixel(int x, int y, int coverage_samples, uint32_t* object) const {
    const RenderSettings& r = s_->scene->render;
    // What the GPU stores for a surface: exposure, tone map, clamp (model/tone_map.h); the
    // background is the clear colour, clamped only.
    auto display = [&](dvec3 c, uint32_t o) {
        return o == UINT32_MAX ? glm::clamp(c, dvec3(0.0), dvec3(1.0)) : display_color(c, r);
    };
    if (coverage_samples <= 1) {
        dvec3 c = colour(pixel_ray(s_->scene->camera, r.width, r.height, x + 0.5, y + 0.5), object);
        return display(c, *object);
    }
    // Stratified sub-pixel rays; each through the display transform as a display shows it, then
    // averaged: the pixel's colour weighted by what covers how much of it.
    const int k = coverage_samples;
    dvec3 sum(0.0);
    uint32_t centre = UINT32_MAX;
    for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) {
            uint32_t o = UINT32_MAX;
            dvec3 c = colour(pixel_ray(s_->scene->camera, r.width, r.height, x + (i + 0.5) / k, y + (j + 0.5) / k), &o);
            sum += display(c, o);
            if (2 * i + 1 == k && 2 * j + 1 == k) centre = o;
            if (centre == UINT32_MAX && o != UINT32_MAX) centre = o;
        }
    *object = centre;
    return sum / double(k * k);
}

size_t TruthSampler::unconverged() const { return s_->unconverged.load(); }
size_t TruthSampler::integrals() const { return s_->integrals.load(); }
int TruthSampler::highest_order() const { return s_->highest.load(); }
size_t TruthSampler::shadow_integrals() const { return s_->shadow_integrals.load(); }
size_t TruthSampler::shadow_evaluations() const { return s_->shadow_evaluations.load(); }
size_t TruthSampler::most_cells() const { return s_->most_cells.load(); }

GroundTruth render_ground_truth(const Scene& scene, const TruthOptions& opt) {
    auto t0 = std::chrono::steady_clock::now();
    const RenderSettings& r = scene.render;
    TruthSampler sampler(scene, opt);
    GroundTruth out;
    out.image = ImageF(r.width, r.height);
    out.object.assign(size_t(r.width) * r.height, UINT32_MAX);
    auto put = [&](int x, int y, dvec3 c) {
        float* px = out.image.at(x, y);
        px[0] = float(c.x);
        px[1] = float(c.y);
        px[2] = float(c.z);
        px[3] = 1.0f;
    };
    parallel_rows(r.height, opt.threads, [&](int y) {
        for (int x = 0; x < r.width; ++x) {
            uint32_t o = UINT32_MAX;
            put(x, y, sampler.pixel(x, y, 1, &o));
            out.object[size_t(y) * r.width + x] = o;
        }
    });
    // Pixel coverage at silhouettes: where a pixel's 3x3 neighbourhood holds more than one object
    // or the background, the pixel is supersampled (object ids stay the centre ray's).
    if (opt.coverage_samples > 1) {
        std::vector<uint8_t> edges = silhouette_mask(out.object, r.width, r.height);
        out.coverage_pixels = size_t(std::count(edges.begin(), edges.end(), uint8_t(1)));
        parallel_rows(r.height, opt.threads, [&](int y) {
            for (int x = 0; x < r.width; ++x) {
                if (!edges[size_t(y) * r.width + x]) continue;
                uint32_t o = UINT32_MAX;
                put(x, y, sampler.pixel(x, y, opt.coverage_samples, &o));
            }
        });
    }
    out.coverage_samples = std::max(opt.coverage_samples, 1);
    out.stats.covered_pixels =
        size_t(std::count_if(out.object.begin(), out.object.end(), [](uint32_t o) { return o != UINT32_MAX; }));
    out.stats.unconverged = sampler.unconverged();
    out.stats.integrals = sampler.integrals();
    out.stats.highest_order = sampler.highest_order();
    out.stats.shadow_integrals = sampler.shadow_integrals();
    out.stats.shadow_evaluations = sampler.shadow_evaluations();
    out.stats.most_cells = sampler.most_cells();
    out.stats.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

std::vector<uint8_t> silhouette_mask(const std::vector<uint32_t>& object, int width, int height) {
    std::vector<uint8_t> mask(size_t(width) * height, 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            uint32_t o = object[size_t(y) * width + x];
            bool edge = false;
            for (int dy = -1; dy <= 1 && !edge; ++dy)
                for (int dx = -1; dx <= 1 && !edge; ++dx) {
                    int xx = std::clamp(x + dx, 0, width - 1), yy = std::clamp(y + dy, 0, height - 1);
                    edge = object[size_t(yy) * width + xx] != o;
                }
            mask[size_t(y) * width + x] = edge;
        }
    return mask;
}

} // namespace glint
