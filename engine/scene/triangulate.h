// Polygon -> triangles, for faces that may be concave or not quite planar.
//
// A face is projected onto the plane of its Newell normal (which also gives its winding). A convex
// face becomes the fan (0, i, i+1), exactly as before, so every primitive and every convex model
// face draws the same triangles and bytes as ever. Any other face (concave, or self-overlapping
// in projection) is ear-clipped (Eberly, "Triangulation by Ear Clipping", 2002): a simple ring,
// concave or not, is covered exactly, with no triangle outside it. A degenerate ring that has no
// ear left (self-intersecting, collinear) clips its remaining corners in order so the work ends.
#pragma once

#include <glint/scene.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace glint {

// Corners of a face, as indices into `positions`.
struct FaceView {
    const std::vector<dvec3>* positions;
    const uint32_t* corners;
    size_t count;
};

// Whether the face, projected onto its plane, turns the same way at every corner and winds once
// (so the fan covers it exactly). Faces of fewer than 4 corners are convex. O(count).
bool is_convex_face(const FaceView& face);

// Appends the face's triangles as corner numbers (0 .. count-1, 3 per triangle) to `out`, in the
// face's winding. Faces of fewer than 3 corners add nothing. Convex faces: the fan, O(count).
// Others: ear clipping, O(count * reflex corners) typically, O(count^3) at worst. Loaded files
// bound the count (OBJ faces have at most 255 corners, glTF only triangles); a mesh built in code
// with a huge concave face pays the cubic worst case.
void triangulate_face(const FaceView& face, std::vector<uint32_t>& out);

} // namespace glint
