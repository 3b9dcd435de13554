// TriMesh2d — the triangle store behind triangulate_2d (2D Delaunay, then constraints).
//
// Layout. Triangle t owns corners v_[3t..3t+2] and neighbour handles n_[3t..3t+2]. An edge
// handle is `3 * t + i`: edge i of t is the one opposite corner i, directed from corner i+1 to
// corner i+2 (mod 3), so t lies on its left. The handle stored for edge i names the triangle
// across it AND which of that triangle's edges it is; adjacency is mutual:
// neighbor(neighbor(h)) == h for every live handle h.
//
// Orientation. Every real triangle is counterclockwise: orient2d(v0, v1, v2) > 0.
//
// Ghost vertex. The outside of the convex hull is tiled by ghost triangles (u, v, kGhost), one
// per hull edge, always with the ghost in corner 2: edge 2 (u -> v) is the hull edge seen from
// outside, i.e. the outside lies to the left of u -> v and the real triangle across edge 2 has
// the edge as v -> u. Consecutive ghosts are glued through their edges 0 and 1, so every edge
// has exactly two triangles and inserting a point outside the hull is the same cavity operation
// as inside (Shewchuk, "Delaunay Mesh Generation", sec. 3.4). The ghost has no coordinates.
//
// Constraint marks. constraint(h) is the index of the input constraint edge that edge h is (a
// whole edge or a piece of one split by a vertex on it), or kNoConstraint; a mark is always
// set on both sides of an edge.
//
// Dead triangles keep their slot (kDead in corner 0) and are reused first. incident(v) is a
// live triangle with v as a corner, kept up to date by new_triangle: every operation here
// (insertion cavities, segment cavities) rebuilds triangles around every vertex it unhooks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tetmesh::plc::cdt2d {

using Handle = std::int32_t;  // 3 * triangle + edge
constexpr int kGhost = -1;
constexpr int kDead = -2;
constexpr int kNoConstraint = -1;
constexpr int kNoTriangle = -1;

inline int triangle_of(Handle h) { return h / 3; }
inline int edge_of(Handle h) { return h % 3; }
inline int next3(int i) { return i == 2 ? 0 : i + 1; }
inline int prev3(int i) { return i == 0 ? 2 : i - 1; }

class TriMesh2d {
 public:
  // `xy` holds 2 doubles per vertex and must outlive the mesh.
  TriMesh2d(const double* xy, int num_vertices);

  const double* point(int v) const { return xy_ + 2 * static_cast<std::size_t>(v); }
  int num_vertices() const { return num_vertices_; }
  int num_slots() const { return static_cast<int>(v_.size() / 3); }

  int vertex(int t, int i) const { return v_[3 * t + i]; }
  bool is_dead(int t) const { return v_[3 * t] == kDead; }
  bool is_ghost(int t) const { return v_[3 * t + 2] == kGhost; }
  Handle neighbor(Handle h) const { return n_[h]; }
  int constraint(Handle h) const { return mark_[h]; }
  int origin(Handle h) const { return v_[3 * triangle_of(h) + next3(edge_of(h))]; }
  int destination(Handle h) const { return v_[3 * triangle_of(h) + prev3(edge_of(h))]; }
  // The handle of t's edge that starts at corner vertex v (v must be a corner of t; else -1).
  // The edge starting at corner k is opposite corner k + 2.
  Handle edge_from(int t, int v) const {
    for (int k = 0; k < 3; ++k)
      if (v_[3 * t + k] == v) return 3 * t + prev3(k);
    return -1;
  }
  int incident(int v) const { return incident_[v]; }

  // A triangle with corners a, b, c in this cyclic order (ccw when real; a ghost corner is
  // rotated into corner 2). Its edges are unglued and unmarked.
  int new_triangle(int a, int b, int c);
  void kill(int t);
  void glue(Handle a, Handle b) {
    n_[a] = b;
    n_[b] = a;
  }
  void set_constraint(Handle h, int edge) {
    mark_[h] = edge;
    mark_[n_[h]] = edge;
  }
  // Copies only this side's mark (the other side already has it).
  void set_constraint_one_side(Handle h, int edge) { mark_[h] = edge; }

  // "" when every invariant above holds (exact orientation included), else the first broken
  // one, naming the triangle.
  std::string check() const;

 private:
  const double* xy_;
  int num_vertices_;
  std::vector<int> v_;
  std::vector<Handle> n_;
  std::vector<int> mark_;
  std::vector<int> incident_;
  std::vector<int> free_;
};

}  // namespace tetmesh::plc::cdt2d
