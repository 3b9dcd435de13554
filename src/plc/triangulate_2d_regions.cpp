#include "plc/triangulate_2d_regions.h"

#include <cstdint>

#include "plc/triangulate_2d_delaunay.h"
#include "predicates/predicates.h"

namespace tetmesh::plc::cdt2d {
namespace {

// The triangle hole point p removes, or kNoTriangle (see the rules in the header).
int hole_triangle(const TriMesh2d& mesh, const double* p, int start, std::uint32_t& rng) {
  const int t = locate_2d(mesh, p, start, rng);
  if (mesh.is_ghost(t)) return kNoTriangle;
  int zeros = 0;
  Handle on_edge = -1;
  for (int i = 0; i < 3; ++i) {
    const Handle h = 3 * t + i;
    if (predicates::orient2d(mesh.point(mesh.origin(h)), mesh.point(mesh.destination(h)), p) == 0) {
      ++zeros;
      on_edge = h;
    }
  }
  if (zeros == 0) return t;
  if (zeros > 1) return kNoTriangle;                               // on a vertex
  if (mesh.origin(on_edge) < mesh.destination(on_edge)) return t;  // t is left of the edge
  const int other = triangle_of(mesh.neighbor(on_edge));
  return mesh.is_ghost(other) ? t : other;
}

}  // namespace

std::vector<bool> facet_triangles(const TriMesh2d& mesh, const std::vector<double>& holes) {
  const int slots = mesh.num_slots();
  std::vector<bool> removed(slots, false);
  std::vector<int> stack;
  int some_real = kNoTriangle;
  for (int t = 0; t < slots; ++t) {
    if (mesh.is_dead(t)) continue;
    if (!mesh.is_ghost(t)) {
      some_real = t;
      continue;
    }
    removed[t] = true;
    const Handle hull = 3 * t + 2;  // the ghost's hull edge
    if (mesh.constraint(hull) != kNoConstraint) continue;
    stack.push_back(triangle_of(mesh.neighbor(hull)));
  }
  if (some_real == kNoTriangle) return std::vector<bool>(slots, false);

  std::uint32_t rng = 0x2545F491u;
  for (std::size_t k = 0; 2 * k + 1 < holes.size(); ++k) {
    const int t = hole_triangle(mesh, holes.data() + 2 * k, some_real, rng);
    if (t != kNoTriangle) stack.push_back(t);
  }

  while (!stack.empty()) {
    const int t = stack.back();
    stack.pop_back();
    if (removed[t]) continue;
    removed[t] = true;
    for (int i = 0; i < 3; ++i) {
      const Handle h = 3 * t + i;
      if (mesh.constraint(h) != kNoConstraint) continue;
      const int n = triangle_of(mesh.neighbor(h));
      if (!removed[n]) stack.push_back(n);
    }
  }
  std::vector<bool> keep(slots, false);
  for (int t = 0; t < slots; ++t) keep[t] = !mesh.is_dead(t) && !removed[t];
  return keep;
}

}  // namespace tetmesh::plc::cdt2d
