#include "truth/ground_truth.h"

#include "model/lighting.h"
#include "scene/camera.h"
#include "truth/exact_surfaces.h"
#include "truth/parallel.h"
#include "truth/quadrature.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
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

} // namespace

GroundTruth render_ground_truth(const Scene& scene, const TruthOptions& opt) {
    auto t0 = std::chrono::steady_clock::now();
    const RenderSettings& r = scene.render;
    std::vector<Light> punctual_only;
    std::vector<AreaSource> areas;
    for (const Light& l : scene.lights) {
        if (l.type != LightType::area) {
            punctual_only.push_back(l);
            continue;
        }
        Light one = l;
        one.samples_u = one.samples_v = 1;
        one.pattern = SamplePattern::grid;
        std::vector<PunctualLight> p = punctual_lights({one});
        areas.push_back({p.at(0), l.area_shape, l.center, l.u, l.v});
    }
    std::vector<PunctualLight> lights = punctual_lights(punctual_only);
    for (int n = 8; n <= std::max(opt.max_order_1d, opt.max_order_2d); n *= 2) (void)gauss_legendre(n);

    // The truth evaluates the full model (with specular) whatever the shading mode under test.
    ShadeContext ctx = shade_context(scene, lights);
    ctx.options.specular = true;

    ExactScene exact(scene, opt.teapot_tessellation);
    GroundTruth out;
    out.image = ImageF(r.width, r.height);
    out.object.assign(size_t(r.width) * r.height, UINT32_MAX);
    std::atomic<size_t> unconverged{0}, integrals{0}, covered{0};
    std::atomic<int> highest{0};
    parallel_rows(r.height, opt.threads, [&](int y) {
        int row_order = 0;
        for (int x = 0; x < r.width; ++x) {
            Ray ray = pixel_ray(scene.camera, r.width, r.height, x + 0.5, y + 0.5);
            SurfaceHit h = exact.intersect(ray);
            dvec3 c = r.background;
            if (h.hit()) {
                bool back = glm::dot(h.geometric, ray.direction) > 0;
                dvec3 n = h.normal;
                if (r.two_sided && back) n = -n;
                Material m = tinted(scene.materials[h.material], h.tint);
                c = shade(ctx, m, h.position, n);
                dvec3 V = view_vector(h.position, n, ctx.eye, ctx.view_dir, ctx.infinite_viewer);
                for (const AreaSource& a : areas) {
                    c += integrate(a, m, h.position, n, V, ctx.options, opt, unconverged, &row_order);
                    integrals.fetch_add(1, std::memory_order_relaxed);
                }
                out.object[size_t(y) * r.width + x] = h.object;
                covered.fetch_add(1, std::memory_order_relaxed);
            }
            c = glm::clamp(c, dvec3(0.0), dvec3(1.0));
            float* px = out.image.at(x, y);
            px[0] = float(c.x);
            px[1] = float(c.y);
            px[2] = float(c.z);
            px[3] = 1.0f;
        }
        int seen = highest.load();
        while (row_order > seen && !highest.compare_exchange_weak(seen, row_order)) {}
    });
    out.stats.unconverged = unconverged.load();
    out.stats.integrals = integrals.load();
    out.stats.covered_pixels = covered.load();
    out.stats.highest_order = highest.load();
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
