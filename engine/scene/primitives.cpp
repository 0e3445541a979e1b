// Tessellation of the analytic primitives (the teapot lives in teapot.cpp). Every maker returns
// faces wound counter-clockwise seen from outside; the winding is derived once per primitive in
// the comment above its face loop.
#include "scene/primitives.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace glint {

namespace {

using glm::dvec2;

// (cos, sin) of 2*pi*k/n with k taken modulo n, exact at quarter turns. A seam vertex (k = n)
// therefore lands bit for bit on the first one (k = 0), and a pole has exactly zero radius, so
// `average` normals weld them (normals.cpp welds exactly equal positions only).
dvec2 unit_circle(int k, int n) {
    k = ((k % n) + n) % n;
    if ((4 * k) % n == 0) {
        switch (4 * k / n) {
        case 0:
            return {1, 0};
        case 1:
            return {0, 1};
        case 2:
            return {-1, 0};
        default:
            return {0, -1};
        }
    }
    const double a = 2 * glm::pi<double>() * k / n;
    return {std::cos(a), std::sin(a)};
}

uint32_t add_vertex(Mesh& mesh, dvec3 position, dvec3 normal) {
    mesh.positions.push_back(position);
    mesh.normals.push_back(normal);
    return uint32_t(mesh.positions.size() - 1);
}

} // namespace

Mesh make_sphere(const SphereShape& s) {
    const int segments = std::max(s.segments, 3);
    const int rings = std::max(s.rings, 2);
    Mesh mesh;
    for (int i = 0; i <= rings; ++i) {
        const dvec2 t = unit_circle(i, 2 * rings); // theta = pi*i/rings: (cos, sin)
        for (int j = 0; j <= segments; ++j) {
            const dvec2 p = unit_circle(j, segments);
            const dvec3 n{t.y * p.x, t.x, t.y * p.y};
            add_vertex(mesh, s.radius * n, n);
        }
    }
    // Along a row, +phi runs toward +Z; down a column, +theta runs toward -Y. At (1,0,0) the
    // order (i,j) -> (i,j+1) -> (i+1,j+1) goes +Z then -Y, and cross(+Z, -Y) = +X: outward.
    const auto at = [&](int i, int j) { return uint32_t(i * (segments + 1) + j); };
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < segments; ++j) {
            if (i == 0)
                mesh.add_face({at(0, j), at(1, j + 1), at(1, j)});
            else if (i == rings - 1)
                mesh.add_face({at(i, j), at(i, j + 1), at(rings, j)});
            else
                mesh.add_face({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
        }
    }
    return mesh;
}

Mesh make_icosphere(const IcosphereShape& s) {
    const int subdivisions = std::clamp(s.subdivisions, 0, 8);
    // The icosahedron's 12 vertices are the cyclic permutations of (0, +-1, +-phi); its 20 faces
    // are the triples of mutually adjacent vertices (edge length 2), each oriented outward.
    const double phi = (1 + std::sqrt(5.0)) / 2;
    std::vector<dvec3> unit;
    for (double a : {-1.0, 1.0}) {
        for (double b : {-phi, phi}) {
            unit.push_back(glm::normalize(dvec3(0, a, b)));
            unit.push_back(glm::normalize(dvec3(a, b, 0)));
            unit.push_back(glm::normalize(dvec3(b, 0, a)));
        }
    }
    const double edge = glm::distance(glm::normalize(dvec3(0, 1, phi)), glm::normalize(dvec3(0, -1, phi)));
    const auto adjacent = [&](uint32_t a, uint32_t b) {
        return std::abs(glm::distance(unit[a], unit[b]) - edge) < 1e-9;
    };
    std::vector<uint32_t> tris;
    for (uint32_t a = 0; a < 12; ++a)
        for (uint32_t b = a + 1; b < 12; ++b)
            for (uint32_t c = b + 1; c < 12; ++c) {
                if (!adjacent(a, b) || !adjacent(b, c) || !adjacent(a, c)) continue;
                const dvec3 n = glm::cross(unit[b] - unit[a], unit[c] - unit[a]);
                const bool outward = glm::dot(n, unit[a] + unit[b] + unit[c]) > 0;
                tris.insert(tris.end(), {a, outward ? b : c, outward ? c : b});
            }

    // Loop-style 1-to-4 split; midpoints are shared between the two triangles of an edge and
    // pushed onto the sphere. Each child keeps its parent's orientation.
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
        const auto midpoint = [&](uint32_t a, uint32_t b) {
            const auto key = std::minmax(a, b);
            auto [it, inserted] = midpoints.try_emplace(key, uint32_t(unit.size()));
            if (inserted) unit.push_back(glm::normalize(unit[a] + unit[b]));
            return it->second;
        };
        std::vector<uint32_t> next;
        for (size_t t = 0; t < tris.size(); t += 3) {
            const uint32_t a = tris[t], b = tris[t + 1], c = tris[t + 2];
            const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            next.insert(next.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
        }
        tris = std::move(next);
    }

    Mesh mesh;
    for (const dvec3& n : unit) add_vertex(mesh, s.radius * n, n);
    for (size_t t = 0; t < tris.size(); t += 3) mesh.add_face(&tris[t], 3);
    return mesh;
}

Mesh make_plane(const PlaneShape& s) {
    const int n = std::max(s.subdivisions, 1);
    Mesh mesh;
    // Vertex (i, k): x from i, z from k, index k*(n+1) + i.
    for (int k = 0; k <= n; ++k)
        for (int i = 0; i <= n; ++i)
            add_vertex(mesh, s.size * dvec3(double(i) / n - 0.5, 0, double(k) / n - 0.5), {0, 1, 0});
    // +Z then +X: cross(+Z, +X) = +Y, so the quad is counter-clockwise seen from +Y.
    const auto at = [&](int i, int k) { return uint32_t(k * (n + 1) + i); };
    for (int k = 0; k < n; ++k)
        for (int i = 0; i < n; ++i) mesh.add_face({at(i, k), at(i, k + 1), at(i + 1, k + 1), at(i + 1, k)});
    return mesh;
}

Mesh make_cube(const CubeShape& s) {
    const int n = std::max(s.subdivisions, 1);
    Mesh mesh;
    // Surface points of an (n+1)^3 lattice, each made once, so that faces of different sides
    // share their edge and corner vertices (the lecture's averaged-normal cube needs that).
    std::vector<int64_t> lattice(size_t(n + 1) * (n + 1) * (n + 1), -1);
    const auto vertex = [&](glm::ivec3 c) {
        int64_t& slot = lattice[(size_t(c.z) * (n + 1) + c.y) * (n + 1) + c.x];
        if (slot < 0) {
            slot = int64_t(mesh.positions.size());
            mesh.positions.push_back(s.size * (dvec3(c) / double(n) - 0.5));
        }
        return uint32_t(slot);
    };
    // Side (axis a, sign): tangents b = a+1, c = a+2 (mod 3), with e_b x e_c = e_a. Stepping +b
    // then +c is counter-clockwise seen from +a; the -a side walks the same quad backwards.
    for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        for (int sign : {-1, 1}) {
            for (int q = 0; q < n; ++q) {
                for (int p = 0; p < n; ++p) {
                    glm::ivec3 corner[4];
                    const int pb[4] = {p, p + 1, p + 1, p}, qc[4] = {q, q, q + 1, q + 1};
                    for (int k = 0; k < 4; ++k) {
                        corner[k][a] = sign > 0 ? n : 0;
                        corner[k][b] = pb[k];
                        corner[k][c] = qc[k];
                    }
                    if (sign > 0)
                        mesh.add_face({vertex(corner[0]), vertex(corner[1]), vertex(corner[2]), vertex(corner[3])});
                    else
                        mesh.add_face({vertex(corner[0]), vertex(corner[3]), vertex(corner[2]), vertex(corner[1])});
                }
            }
        }
    }
    return mesh;
}

Mesh make_cylinder(const CylinderShape& s) {
    const int segments = std::max(s.segments, 3);
    const double y0 = -s.height / 2, y1 = s.height / 2;
    Mesh mesh;
    // Side: column j holds vertex 2j (bottom) and 2j+1 (top); column `segments` is the seam copy.
    for (int j = 0; j <= segments; ++j) {
        const dvec2 p = unit_circle(j, segments);
        const dvec3 n{p.x, 0, p.y};
        add_vertex(mesh, {s.radius * p.x, y0, s.radius * p.y}, n);
        add_vertex(mesh, {s.radius * p.x, y1, s.radius * p.y}, n);
    }
    // Up (+Y) then along +phi (+Z at phi = 0): cross(+Y, +Z) = +X, outward.
    for (int j = 0; j < segments; ++j) {
        const uint32_t b = uint32_t(2 * j);
        mesh.add_face({b, b + 1, b + 3, b + 2});
    }
    if (!s.caps) return mesh;
    // Caps: one polygon each with its own vertices (normal +-Y). Increasing phi is clockwise seen
    // from +Y, so the top cap lists the ring backwards and the bottom cap forwards.
    std::vector<uint32_t> top, bottom;
    for (int j = 0; j < segments; ++j) {
        const dvec2 p = unit_circle(j, segments);
        bottom.push_back(add_vertex(mesh, {s.radius * p.x, y0, s.radius * p.y}, {0, -1, 0}));
        top.push_back(add_vertex(mesh, {s.radius * p.x, y1, s.radius * p.y}, {0, 1, 0}));
    }
    std::reverse(top.begin(), top.end());
    mesh.add_face(top.data(), top.size());
    mesh.add_face(bottom.data(), bottom.size());
    return mesh;
}

Mesh make_torus(const TorusShape& s) {
    const int segments = std::max(s.segments, 3);
    const int rings = std::max(s.rings, 3);
    Mesh mesh;
    // Vertex (i, j), index i*(rings+1) + j: phi = 2*pi*i/segments around Y from +X toward +Z,
    // theta = 2*pi*j/rings around the tube from the outer equator toward +Y.
    for (int i = 0; i <= segments; ++i) {
        const dvec2 p = unit_circle(i, segments);
        for (int j = 0; j <= rings; ++j) {
            const dvec2 t = unit_circle(j, rings);
            const dvec3 n{t.x * p.x, t.y, t.x * p.y};
            const double r = s.major_radius + s.minor_radius * t.x;
            add_vertex(mesh, {r * p.x, s.minor_radius * t.y, r * p.y}, n);
        }
    }
    // At phi = theta = 0: +theta is +Y, +phi is +Z, cross(+Y, +Z) = +X, outward.
    const auto at = [&](int i, int j) { return uint32_t(i * (rings + 1) + j); };
    for (int i = 0; i < segments; ++i)
        for (int j = 0; j < rings; ++j) mesh.add_face({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
    return mesh;
}

Mesh make_zigzag(const ZigzagShape& s) {
    const int folds = std::max(s.folds, 1);
    // Profile in XZ: `folds` fold lines at x = -w/2 + (k + 1/2) w/folds, alternately a ridge
    // (z = +amplitude, k even) and a valley (z = -amplitude), plus an end line at each x = -+w/2
    // at z = 0. The end segments are half segments (half the run, half the rise), so every face
    // has slope +-2*amplitude*folds/width and the two faces at a fold are mirror images: their
    // normals (-+s, 0, 1)/sqrt(1+s^2) sum to a multiple of +Z, which is the lecture's case where
    // averaged normals hide the corrugation from Gouraud and Phong shading.
    // The end lines are the strip's boundary: each of their vertices lies on one face only, so
    // its averaged normal is that face's normal. No strip of planar faces can avoid this (at a
    // boundary vertex there is nothing to mirror the face against), so only the end vertices are
    // tilted; half segments keep their tilt equal to every other face's.
    std::vector<dvec2> profile{{-s.width / 2, 0}};
    for (int k = 0; k < folds; ++k)
        profile.push_back({s.width * ((k + 0.5) / folds - 0.5), k % 2 == 0 ? s.amplitude : -s.amplitude});
    profile.push_back({s.width / 2, 0});

    Mesh mesh; // no normals: normals.cpp derives them (average, or face for `automatic`)
    for (const dvec2& p : profile) {
        mesh.positions.push_back({p.x, -s.depth / 2, p.y});
        mesh.positions.push_back({p.x, s.depth / 2, p.y});
    }
    // +X then +Y: cross(+X, +Y) = +Z, counter-clockwise seen from +Z.
    for (uint32_t c = 0; c + 1 < profile.size(); ++c) mesh.add_face({2 * c, 2 * c + 2, 2 * c + 3, 2 * c + 1});
    return mesh;
}

Mesh make_disk(const DiskShape& s) {
    const int segments = std::max(s.segments, 3);
    Mesh mesh;
    // A fan from a centre vertex (index 0) rather than one polygon, so that Gouraud and Phong
    // shading have an interior vertex to interpolate from; ring vertex j is index 1 + j.
    add_vertex(mesh, {0, 0, 0}, {0, 1, 0});
    for (int j = 0; j < segments; ++j) {
        const dvec2 p = unit_circle(j, segments);
        add_vertex(mesh, {s.radius * p.x, 0, s.radius * p.y}, {0, 1, 0});
    }
    // Increasing phi is clockwise seen from +Y, so each triangle goes centre, j+1, j.
    for (int j = 0; j < segments; ++j) mesh.add_face({0, uint32_t(1 + (j + 1) % segments), uint32_t(1 + j)});
    return mesh;
}

Mesh tessellate(const Shape& shape) {
    struct Visitor {
        Mesh operator()(const SphereShape& s) const { return make_sphere(s); }
        Mesh operator()(const IcosphereShape& s) const { return make_icosphere(s); }
        Mesh operator()(const PlaneShape& s) const { return make_plane(s); }
        Mesh operator()(const CubeShape& s) const { return make_cube(s); }
        Mesh operator()(const CylinderShape& s) const { return make_cylinder(s); }
        Mesh operator()(const TorusShape& s) const { return make_torus(s); }
        Mesh operator()(const TeapotShape& s) const { return make_teapot(s); }
        Mesh operator()(const ZigzagShape& s) const { return make_zigzag(s); }
        Mesh operator()(const DiskShape& s) const { return make_disk(s); }
        Mesh operator()(const MeshShape& s) const { return s.mesh ? *s.mesh : Mesh{}; }
    };
    return std::visit(Visitor{}, shape);
}

} // namespace glint
