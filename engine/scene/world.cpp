// World geometry: tessellate, give normals, transform, concatenate, triangulate.
#include "scene/world.h"

#include "scene/normals.h"
#include "scene/primitives.h"
#include "scene/triangulate.h"

#include <algorithm>
#include <cmath>

namespace glint {

namespace {

// Inverse transpose of the upper 3x3 up to a positive factor: for columns a, b, c it is
// [b x c, c x a, a x b] / det. Dropping |det| keeps it defined for a singular (flattening)
// transform; the sign of det is kept so that normals stay on the outside under a mirror.
glm::dmat3 normal_matrix(const glm::dmat3& m) {
    const double det = glm::determinant(m);
    const double sign = det < 0 ? -1.0 : 1.0;
    return sign * glm::dmat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}

// Cubes and zig-zags have no shape normals; `automatic` shows their facets.
NormalMode effective_mode(const Object& object) {
    const bool faceted =
        std::holds_alternative<CubeShape>(object.shape) || std::holds_alternative<ZigzagShape>(object.shape);
    return object.normals == NormalMode::automatic && faceted ? NormalMode::face : object.normals;
}

} // namespace

WorldMesh build_world(const Scene& scene) {
    WorldMesh world;
    for (size_t o = 0; o < scene.objects.size(); ++o) {
        const Object& object = scene.objects[o];
        const Mesh mesh = with_normals(tessellate(object.shape), effective_mode(object), object.crease_deg);
        const glm::dmat3 linear(object.transform);
        const glm::dmat3 nmat = normal_matrix(linear);
        // A mirroring transform turns counter-clockwise into clockwise seen from outside; such
        // faces are listed backwards, keeping their first vertex first (v0, vn-1, ..., v1).
        const bool mirrored = glm::determinant(linear) < 0;
        const bool tinted = mesh.colors.size() == mesh.positions.size();
        const uint32_t base = uint32_t(world.positions.size());

        // Vertices. The transform is taken as affine (w stays 1), as the scene's TRS matrices are.
        std::vector<bool> bad_normal(mesh.positions.size(), false);
        for (size_t v = 0; v < mesh.positions.size(); ++v) {
            world.positions.push_back(dvec3(object.transform * glm::dvec4(mesh.positions[v], 1)));
            const dvec3 n = nmat * mesh.normals[v];
            const double len = glm::length(n);
            bad_normal[v] = !(std::isfinite(len) && len > 0);
            world.normals.push_back(bad_normal[v] ? dvec3(0, 1, 0) : n / len);
            world.tints.push_back(tinted ? mesh.colors[v] : dvec3(1));
            world.materials.push_back(object.material);
            world.uv0.push_back(mesh.uv0.size() == mesh.positions.size() ? mesh.uv0[v] : dvec2(0.0));
            world.uv1.push_back(mesh.uv1.size() == mesh.positions.size() ? mesh.uv1[v] : dvec2(0.0));
        }

        // Faces, their world-space normals and centroids, and their triangles.
        std::vector<uint32_t> face, corners;
        for (size_t f = 0; f < mesh.face_count(); ++f) {
            const uint32_t* src = mesh.face_indices.data() + mesh.face_offsets[f];
            const size_t count = mesh.face_size(f);
            face.assign(src, src + count);
            if (mirrored && count > 2) std::reverse(face.begin() + 1, face.end());
            for (uint32_t& v : face) v += base;

            const uint32_t face_index = uint32_t(world.face_count());
            world.face_indices.insert(world.face_indices.end(), face.begin(), face.end());
            world.face_offsets.push_back(uint32_t(world.face_indices.size()));
            dvec3 fn = newell_normal(world.positions, face.data(), face.size());
            if (fn == dvec3(0)) fn = {0, 1, 0};
            world.face_normals.push_back(fn);
            dvec3 centroid(0);
            for (uint32_t v : face) centroid += world.positions[v];
            world.face_centroids.push_back(count ? centroid / double(count) : centroid);
            world.face_materials.push_back(object.material);
            world.face_objects.push_back(uint32_t(o));
            corners.clear();
            triangulate_face({&world.positions, face.data(), face.size()}, corners);
            for (size_t k = 0; k < corners.size(); k += 3) {
                for (size_t j = 0; j < 3; ++j) world.triangles.push_back(face[corners[k + j]]);
                world.triangle_corners.insert(world.triangle_corners.end(), corners.begin() + std::ptrdiff_t(k),
                                              corners.begin() + std::ptrdiff_t(k + 3));
                world.triangle_faces.push_back(face_index);
            }
            // A normal the transform annihilated (a flattening scale) takes its face's normal.
            for (uint32_t v : face)
                if (bad_normal[v - base]) bad_normal[v - base] = false, world.normals[v] = fn;
        }
    }
    return world;
}

} // namespace glint
