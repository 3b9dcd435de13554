#include "plc/triangulate_2d_mesh.h"

#include "predicates/predicates.h"

namespace tetmesh::plc::cdt2d {

TriMesh2d::TriMesh2d(const double* xy, int num_vertices)
    : xy_(xy), num_vertices_(num_vertices), incident_(num_vertices, kNoTriangle) {
  // A triangulation of n points has at most 2n - 2 triangles, ghosts included; insertion
  // cavities reuse their slots. Room for them up front: no regrowth while meshing.
  const std::size_t n = num_vertices > 0 ? static_cast<std::size_t>(num_vertices) : 0;
  const std::size_t slots = 3 * (2 * n + 4);
  v_.reserve(slots);
  n_.reserve(slots);
  mark_.reserve(slots);
}

int TriMesh2d::new_triangle(int a, int b, int c) {
  if (a == kGhost) {
    const int g = a;
    a = b, b = c, c = g;
  } else if (b == kGhost) {
    const int g = b;
    b = a, a = c, c = g;
  }
  const int corners[3] = {a, b, c};
  int t;
  if (!free_.empty()) {
    t = free_.back();
    free_.pop_back();
    for (int k = 0; k < 3; ++k) {
      v_[3 * t + k] = corners[k];
      n_[3 * t + k] = -1;
      mark_[3 * t + k] = kNoConstraint;
    }
  } else {
    t = num_slots();
    for (int k = 0; k < 3; ++k) {
      v_.push_back(corners[k]);
      n_.push_back(-1);
      mark_.push_back(kNoConstraint);
    }
  }
  for (int k = 0; k < 3; ++k)
    if (corners[k] != kGhost) incident_[corners[k]] = t;
  return t;
}

void TriMesh2d::kill(int t) {
  v_[3 * t] = kDead;
  free_.push_back(t);
}

std::string TriMesh2d::check() const {
  const int slots = num_slots();
  for (int t = 0; t < slots; ++t) {
    if (is_dead(t)) continue;
    const std::string name = "triangle " + std::to_string(t);
    for (int k = 0; k < 2; ++k)
      if (v_[3 * t + k] == kGhost) return name + " has the ghost outside corner 2";
    if (!is_ghost(t) &&
        predicates::orient2d(point(v_[3 * t]), point(v_[3 * t + 1]), point(v_[3 * t + 2])) <= 0)
      return name + " is not counterclockwise";
    for (int i = 0; i < 3; ++i) {
      const Handle h = 3 * t + i, o = n_[h];
      if (o < 0 || o >= 3 * slots || is_dead(triangle_of(o)))
        return name + " edge " + std::to_string(i) + " has no live neighbour";
      if (n_[o] != h) return name + " edge " + std::to_string(i) + " adjacency is not mutual";
      if (origin(o) != destination(h) || destination(o) != origin(h))
        return name + " edge " + std::to_string(i) + " does not match its neighbour";
      if (mark_[o] != mark_[h]) return name + " edge " + std::to_string(i) + " marked one side";
    }
  }
  for (int v = 0; v < num_vertices_; ++v) {
    const int t = incident_[v];
    if (t == kNoTriangle) continue;
    if (is_dead(t) || edge_from(t, v) < 0)
      return "vertex " + std::to_string(v) + " has a stale incident triangle";
  }
  return "";
}

}  // namespace tetmesh::plc::cdt2d
