// Triangular faces of a tetrahedral mesh for the .face output (manual 4.1.5).
#pragma once

#include <cstdint>
#include <vector>

namespace tetmesh::output {

// Corners of face f of a tet (opposite corner f), ordered so that the face's normal points
// into the tet: (face, corner f) is positively oriented, as tetgen writes faces.
constexpr int kFaceCorners[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};

// Input: tets (4 per tet, positively oriented), neighbors (4 per tet, neighbour i opposite
// corner i, -1 outside). Output (replaced): trifaces (3 per face) and markers (one per face).
// Without all_faces: the boundary faces (marker 1). With all_faces (-f): every face once,
// boundary faces marker 1, interior faces 0. Faces are listed tet by tet, each from the
// lower-numbered of its tets, so the order follows the .ele file.
void build_faces(const std::vector<int>& tets, const std::vector<int>& neighbors, bool all_faces,
                 std::vector<int>& trifaces, std::vector<int>& markers);

// Faces in a hull mask (bit f: face f of the tet is on the hull).
inline int hull_face_count(std::uint8_t mask) {
  return (mask & 1) + (mask >> 1 & 1) + (mask >> 2 & 1) + (mask >> 3 & 1);
}

// The boundary faces only (marker 1), from a hull mask per tet (bit f: face f is on the hull)
// instead of neighbours; the same faces in the same order as build_faces without all_faces.
void build_hull_faces(const std::vector<int>& tets, const std::vector<std::uint8_t>& hull_faces,
                      std::vector<int>& trifaces, std::vector<int>& markers);

}  // namespace tetmesh::output
