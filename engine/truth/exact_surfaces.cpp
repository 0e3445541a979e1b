#include "truth/exact_surfaces.h"

#include "model/texturing.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace glint {

namespace {

enum class Kind { sphere, plane, disk, cylinder, torus, box };

// Smallest root t > t_min of a t^2 + b t + c = 0 that passes `accept`.
template <class F>
bool first_quadratic_root(double a, double b, double c, double t_min, F accept, double* t_out) {
    double disc = b * b - 4 * a * c;
    if (disc < 0 || a == 0) return false;
    double s = std::sqrt(disc);
    // Numerically stable pair (no cancellation).
    double q = -0.5 * (b + (b >= 0 ? s : -s));
    double r0 = q / a, r1 = q != 0 ? c / q : r0;
    if (r0 > r1) std::swap(r0, r1);
    for (double t : {r0, r1})
        if (t > t_min && accept(t)) {
            *t_out = t;
            return true;
        }
    return false;
}

} // namespace

struct ExactScene::Analytic {
    Kind kind;
    double a = 1, b = 1; // radius/size, second parameter (height, minor radius)
    bool caps = true;
    dmat4 to_object{1.0};
    dmat4 to_world{1.0};
    glm::dmat3 normal_matrix{1.0};
    uint32_t material = 0, object = 0;

    // Object-space hit: t along (o + t d) with d not normalised (t is the world-space t).
    bool hit(dvec3 o, dvec3 d, double* t, dvec3* n) const {
        const double eps = 1e-9;
        switch (kind) {
        case Kind::sphere: {
            if (!first_quadratic_root(
                    glm::dot(d, d), 2 * glm::dot(o, d), glm::dot(o, o) - a * a, eps, [](double) { return true; }, t))
                return false;
            *n = (o + *t * d) / a;
            return true;
        }
        case Kind::plane:
        case Kind::disk: {
            if (d.y == 0) return false;
            double tt = -o.y / d.y;
            if (tt <= eps) return false;
            dvec3 p = o + tt * d;
            bool inside = kind == Kind::plane ? (std::abs(p.x) <= a / 2 && std::abs(p.z) <= a / 2)
                                              : (p.x * p.x + p.z * p.z <= a * a);
            if (!inside) return false;
            *t = tt;
            *n = dvec3(0, 1, 0);
            return true;
        }
        case Kind::cylinder: {
            double best = std::numeric_limits<double>::infinity();
            dvec3 bn{0};
            double ts;
            if (first_quadratic_root(
                    d.x * d.x + d.z * d.z, 2 * (o.x * d.x + o.z * d.z), o.x * o.x + o.z * o.z - a * a, eps,
                    [&](double tt) { return std::abs(o.y + tt * d.y) <= b / 2; }, &ts)) {
                best = ts;
                dvec3 p = o + ts * d;
                bn = dvec3(p.x, 0, p.z) / a;
            }
            if (caps && d.y != 0)
                for (double y : {-b / 2, b / 2}) {
                    double tt = (y - o.y) / d.y;
                    dvec3 p = o + tt * d;
                    if (tt > eps && tt < best && p.x * p.x + p.z * p.z <= a * a) {
                        best = tt;
                        bn = dvec3(0, y > 0 ? 1 : -1, 0);
                    }
                }
            if (!std::isfinite(best)) return false;
            *t = best;
            *n = bn;
            return true;
        }
        case Kind::box: {
            double h = a / 2, t0 = -std::numeric_limits<double>::infinity(), t1 = -t0;
            int axis0 = 0, axis1 = 0;
            for (int k = 0; k < 3; ++k) {
                if (d[k] == 0) {
                    if (std::abs(o[k]) > h) return false;
                    continue;
                }
                double ta = (-h - o[k]) / d[k], tb = (h - o[k]) / d[k];
                if (ta > tb) std::swap(ta, tb);
                if (ta > t0) t0 = ta, axis0 = k;
                if (tb < t1) t1 = tb, axis1 = k;
            }
            if (t0 > t1 || t1 <= eps) return false;
            int axis = t0 > eps ? axis0 : axis1;
            double tt = t0 > eps ? t0 : t1;
            dvec3 p = o + tt * d;
            dvec3 nn(0);
            nn[axis] = p[axis] > 0 ? 1 : -1;
            *t = tt;
            *n = nn;
            return true;
        }
        case Kind::torus: {
            // Sphere tracing on the exact distance field, in units of the unit direction.
            double len = glm::length(d);
            dvec3 u = d / len;
            double R = a, r = b;
            auto sdf = [&](dvec3 p) { return glm::length(glm::dvec2(glm::length(glm::dvec2(p.x, p.z)) - R, p.y)) - r; };
            double tb0, tb1;
            {
                double bb = glm::dot(o, u), cc = glm::dot(o, o) - (R + r) * (R + r), disc = bb * bb - cc;
                if (disc < 0) return false;
                tb0 = std::max(-bb - std::sqrt(disc), 0.0);
                tb1 = -bb + std::sqrt(disc);
            }
            double s = tb0;
            for (int i = 0; i < 4000 && s <= tb1; ++i) {
                double dist = sdf(o + s * u);
                if (dist < 1e-12 * (R + r)) {
                    if (s * 1.0 <= eps * len) return false;
                    dvec3 p = o + s * u;
                    dvec3 q = glm::normalize(dvec3(p.x, 0, p.z)) * R;
                    *n = glm::normalize(p - q);
                    *t = s / len;
                    return true;
                }
                s += dist;
            }
            return false;
        }
        }
        return false;
    }
};

struct ExactScene::MeshPart {
    WorldMesh world;
    std::unique_ptr<TriangleBvh> bvh;
    uint32_t object = 0;
};

ExactScene::ExactScene(const Scene& scene, int teapot_tessellation) : scene_(&scene) {
    for (uint32_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        auto analytic = std::make_unique<Analytic>();
        bool is_analytic = true;
        std::visit(
            [&](const auto& s) {
                using T = std::decay_t<decltype(s)>;
                if constexpr (std::is_same_v<T, SphereShape> || std::is_same_v<T, IcosphereShape>) {
                    analytic->kind = Kind::sphere;
                    analytic->a = s.radius;
                } else if constexpr (std::is_same_v<T, PlaneShape>) {
                    analytic->kind = Kind::plane;
                    analytic->a = s.size;
                } else if constexpr (std::is_same_v<T, DiskShape>) {
                    analytic->kind = Kind::disk;
                    analytic->a = s.radius;
                } else if constexpr (std::is_same_v<T, CylinderShape>) {
                    analytic->kind = Kind::cylinder;
                    analytic->a = s.radius;
                    analytic->b = s.height;
                    analytic->caps = s.caps;
                } else if constexpr (std::is_same_v<T, TorusShape>) {
                    analytic->kind = Kind::torus;
                    analytic->a = s.major_radius;
                    analytic->b = s.minor_radius;
                } else if constexpr (std::is_same_v<T, CubeShape>) {
                    analytic->kind = Kind::box;
                    analytic->a = s.size;
                } else {
                    is_analytic = false;
                }
            },
            o.shape);
        // Averaged or face normals on a curved analytic shape are not its exact surface; the
        // truth keeps the exact normal regardless (that is what the methods approximate).
        if (is_analytic) {
            analytic->to_world = o.transform;
            analytic->to_object = glm::inverse(o.transform);
            analytic->normal_matrix = glm::transpose(glm::dmat3(analytic->to_object));
            analytic->material = o.material;
            analytic->object = i;
            analytic_.push_back(std::move(analytic));
            continue;
        }
        Scene single;
        single.objects.push_back(o);
        // The exact surface of a zig-zag strip is its facets; a teapot's normals come from its
        // patches. Averaged normals are a method under test, not the truth.
        if (std::holds_alternative<ZigzagShape>(o.shape)) single.objects.back().normals = NormalMode::face;
        if (std::holds_alternative<TeapotShape>(o.shape)) single.objects.back().normals = NormalMode::automatic;
        if (auto* t = std::get_if<TeapotShape>(&single.objects.back().shape))
            t->tessellation = std::max(t->tessellation, teapot_tessellation);
        single.materials = scene.materials;
        single.render = scene.render;
        auto part = std::make_unique<MeshPart>();
        part->world = build_world(single);
        part->bvh = std::make_unique<TriangleBvh>(part->world);
        part->object = i;
        meshes_.push_back(std::move(part));
    }
}

ExactScene::~ExactScene() = default;

SurfaceHit ExactScene::intersect(const Ray& ray) const {
    SurfaceHit best;
    for (const auto& a : analytic_) {
        dvec3 o = dvec3(a->to_object * glm::dvec4(ray.origin, 1.0));
        dvec3 d = dvec3(a->to_object * glm::dvec4(ray.direction, 0.0));
        double t;
        dvec3 n;
        if (!a->hit(o, d, &t, &n) || t >= best.t) continue;
        best.t = t;
        best.position = ray.origin + t * ray.direction;
        best.normal = glm::normalize(a->normal_matrix * n);
        best.geometric = best.normal;
        best.tint = dvec3(1);
        best.material = a->material;
        best.object = a->object;
    }
    for (const auto& m : meshes_) {
        const WorldMesh& w = m->world;
        Hit h = m->bvh->intersect(ray, 1e-9, best.t);
        // Holes (culled back faces, masked texels): the ray goes on.
        for (; h.hit(); h = m->bvh->intersect(ray, h.t, best.t)) {
            const Material& mat = scene_->materials[w.materials[w.triangles[3 * h.triangle]]];
            if (!material_has_surface_inputs(mat) && back_face(scene_->render, mat) != BackFace::culled) break;
            uint32_t i0 = w.triangles[3 * h.triangle], i1 = w.triangles[3 * h.triangle + 1],
                     i2 = w.triangles[3 * h.triangle + 2];
            double b0 = 1 - h.b1 - h.b2;
            dvec3 ng = glm::cross(w.positions[i1] - w.positions[i0], w.positions[i2] - w.positions[i0]);
            if (glm::dot(ng, ray.direction) > 0 && back_face(scene_->render, mat) == BackFace::culled) continue;
            const SurfaceTexels t = surface_texels(*scene_, mat, b0 * w.uv0[i0] + h.b1 * w.uv0[i1] + h.b2 * w.uv0[i2],
                                                   b0 * w.uv1[i0] + h.b1 * w.uv1[i1] + h.b2 * w.uv1[i2]);
            if (!masked_out(mat, t.alpha)) break;
        }
        if (!h.hit()) continue;
        uint32_t i0 = w.triangles[3 * h.triangle], i1 = w.triangles[3 * h.triangle + 1],
                 i2 = w.triangles[3 * h.triangle + 2];
        double b0 = 1 - h.b1 - h.b2;
        dvec3 ng = glm::cross(w.positions[i1] - w.positions[i0], w.positions[i2] - w.positions[i0]);
        double lg = glm::length(ng);
        dvec3 n = b0 * w.normals[i0] + h.b1 * w.normals[i1] + h.b2 * w.normals[i2];
        double ln = glm::length(n);
        best.t = h.t;
        best.position = ray.origin + h.t * ray.direction;
        best.geometric = lg > 0 ? ng / lg : dvec3(0, 1, 0);
        best.normal = ln > 1e-20 ? n / ln : best.geometric;
        best.tint = b0 * w.tints[i0] + h.b1 * w.tints[i1] + h.b2 * w.tints[i2];
        best.uv0 = b0 * w.uv0[i0] + h.b1 * w.uv0[i1] + h.b2 * w.uv0[i2];
        best.uv1 = b0 * w.uv1[i0] + h.b1 * w.uv1[i1] + h.b2 * w.uv1[i2];
        best.material = w.materials[i0];
        best.object = m->object;
    }
    return best;
}

} // namespace glint
