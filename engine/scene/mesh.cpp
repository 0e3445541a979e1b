#include <glint/scene.h>

namespace glint {

void Mesh::add_face(const uint32_t* vertices, size_t count) {
    face_indices.insert(face_indices.end(), vertices, vertices + count);
    face_offsets.push_back(uint32_t(face_indices.size()));
}

void Mesh::add_face(std::initializer_list<uint32_t> vertices) { add_face(vertices.begin(), vertices.size()); }

} // namespace glint
