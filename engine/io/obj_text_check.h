// What tinyobjloader would take on trust in an OBJ or MTL file, checked on the text first.
//
// Debian's tinyobjloader (2.0.0rc10) parses numbers and indices without reporting failures:
// - a face's corner count is stored in an unsigned char, so a face of 256 or more corners wraps
//   (100 000 corners read as 160) and every later face is read from the wrong corners;
// - indices go through atoi, which is undefined past INT_MAX; 99999999999999999999 became -1, a
//   relative index to the last vertex;
// - "nan", "inf" and other non-numbers read as 0 (`v nan 0 0`, `Ka nan 0 0`).
// Each of those rendered a wrong image with exit 0. These checks refuse them, naming the line.
#pragma once

#include <string>

namespace glint {

// The most corners an OBJ face may have (tinyobjloader's unsigned char count).
inline constexpr size_t max_obj_face_corners = 255;

// Empty when the OBJ text is safe to hand to tinyobjloader, else "line N: <what>":
// - `v`, `vn`, `vt`: every value a finite decimal number;
// - `f`, `l`, `p`: every index a non-zero integer that fits in 32 bits (sign allowed, for
//   relative indices), `f` at most max_obj_face_corners corners.
// `short_faces` (optional) counts `f` statements of 1 or 2 corners, which tinyobjloader drops,
// and `first_short_face` is the line of the first, so the loader can say once what it dropped.
struct ShortFaces {
    size_t count = 0;
    size_t first_line = 0;
};
std::string check_obj_text(const std::string& text, ShortFaces* short_faces = nullptr);

// The same for an MTL file: the values of Ka, Kd, Ks, Ke, Tf, Ns, Ni, d and Tr finite numbers.
std::string check_mtl_text(const std::string& text);

} // namespace glint
