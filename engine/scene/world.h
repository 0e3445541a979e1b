// World geometry: every object tessellated, given normals, transformed to world space and
// concatenated. The one geometry that the Vulkan renderer and the CPU renderers both consume.
#pragma once

#include <glint/scene.h>

#include <vector>

namespace glint {

struct WorldMesh {
    // Per vertex (world space; normals unit length, transformed by the inverse transpose).
    std::vector<dvec3> positions;
    std::vector<dvec3> normals;
    std::vector<dvec3> tints;        // vertex colour (1,1,1 when the mesh has none)
    std::vector<uint32_t> materials; // material index of the vertex's object
    std::vector<dvec2> uv0, uv1;     // texture coordinates (0,0 when the mesh has none)
    // Per polygon face.
    std::vector<uint32_t> face_offsets{0};
    std::vector<uint32_t> face_indices;
    std::vector<dvec3> face_normals;   // world-space unit normal (Newell), +Y when degenerate
    std::vector<dvec3> face_centroids; // average of the face's world-space vertices
    std::vector<uint32_t> face_materials;
    std::vector<uint32_t> face_objects;
    // Triangulation of the faces (scene/triangulate.h: the fan for convex faces, ear clipping
    // for concave ones): 3 vertex indices per triangle, the same 3 as corner numbers within the
    // face (0 .. face size - 1), and each triangle's face. A face's triangles are consecutive.
    std::vector<uint32_t> triangles;
    std::vector<uint32_t> triangle_corners;
    std::vector<uint32_t> triangle_faces;

    size_t face_count() const { return face_offsets.size() - 1; }
    size_t triangle_count() const { return triangle_faces.size(); }
};

WorldMesh build_world(const Scene& scene);

} // namespace glint
