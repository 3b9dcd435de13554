#include "output/faces.h"

#include <cstddef>

#include "memory/huge_pages.h"

namespace tetmesh::output {

void build_faces(const std::vector<int>& tets, const std::vector<int>& neighbors, bool all_faces,
                 std::vector<int>& trifaces, std::vector<int>& markers) {
  trifaces.clear();
  markers.clear();
  const std::size_t n = tets.size() / 4;
  std::size_t boundary_faces = 0;
  for (int across : neighbors) boundary_faces += across < 0 ? 1 : 0;
  // Every interior face is shared by two tets.
  const std::size_t count = all_faces ? (4 * n + boundary_faces) / 2 : boundary_faces;
  memory::reserve_huge(trifaces, 3 * count);
  memory::reserve_huge(markers, count);
  for (std::size_t t = 0; t < n; ++t) {
    for (int f = 0; f < 4; ++f) {
      const int across = neighbors[4 * t + f];
      const bool boundary = across < 0;
      if (!boundary && (!all_faces || static_cast<std::size_t>(across) < t)) continue;
      for (int k = 0; k < 3; ++k) trifaces.push_back(tets[4 * t + kFaceCorners[f][k]]);
      markers.push_back(boundary ? 1 : 0);
    }
  }
}

void build_hull_faces(const std::vector<int>& tets, const std::vector<std::uint8_t>& hull_faces,
                      std::vector<int>& trifaces, std::vector<int>& markers) {
  trifaces.clear();
  markers.clear();
  std::size_t count = 0;
  for (std::uint8_t mask : hull_faces) count += static_cast<std::size_t>(hull_face_count(mask));
  trifaces.reserve(3 * count);
  markers.assign(count, 1);
  for (std::size_t t = 0; t < hull_faces.size(); ++t) {
    if (hull_faces[t] == 0) continue;
    for (int f = 0; f < 4; ++f)
      if (hull_faces[t] >> f & 1)
        for (int k = 0; k < 3; ++k) trifaces.push_back(tets[4 * t + kFaceCorners[f][k]]);
  }
}

}  // namespace tetmesh::output
