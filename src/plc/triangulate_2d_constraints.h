// Constraint edges of triangulate_2d, inserted one at a time into a triangulation of all the
// vertices.
//
// Invariant kept: the triangulation is constrained Delaunay for the vertices and the edges
// inserted so far, and each of those edges is a union of marked triangle edges.
//
// Following Anglada ("An improved incremental algorithm for constructing restricted Delaunay
// triangulations", 1997) and Shewchuk's lecture notes on CDTs: the triangles that segment a-b
// crosses are removed, leaving two pseudo-polygons (the chains of vertices left and right of
// a-b); each is retriangulated by picking the chain vertex c whose circle through a, b, c holds
// no other chain vertex, emitting a-b-c and recursing on both sub-chains. A vertex exactly on
// a-b ends the current piece there: a-b is inserted as a-w, w-b (as is an existing edge along
// it). Crossing a marked edge means two constraints cross properly.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "plc/triangulate_2d_mesh.h"

namespace tetmesh::plc::cdt2d {

class ConstraintInserter {
 public:
  // `edges` holds 2 vertex ids per constraint edge (checked: in range, distinct ends).
  ConstraintInserter(TriMesh2d& mesh, const std::vector<int>& edges) : mesh_(mesh), edges_(edges) {}

  // Makes constraint edge `edge` (a union of) marked triangle edges. Throws
  // Error{Infeasible} "constraint edges a-b and c-d cross" when it crosses a marked edge.
  void insert(int edge);

 private:
  struct Outside {
    Handle handle;   // the edge on the triangle that stays
    int constraint;  // its mark
  };
  struct Range {  // chain_[begin, end) lies left of u -> v, in order from u to v
    int u, v;
    std::size_t begin, end;
  };

  // From a towards b: marks an existing edge along a-b and returns its other end, or finds
  // the triangle around a that a-b leaves through its far edge (returned as handle, -1 else).
  int step_from(int a, int b, int edge, Handle& crossed);
  // Walks from the crossed edge to the first vertex on a-b (returned), filling the chains and
  // the crossed triangles.
  int walk(int a, int b, int edge, Handle crossed);
  void retriangulate(int a, int e, int edge);
  void triangulate_chain(int u, int v, const std::vector<int>& chain);
  [[noreturn]] void throw_crossing(int edge, Handle crossed) const;

  TriMesh2d& mesh_;
  const std::vector<int>& edges_;
  std::uint32_t stamp_counter_ = 0;
  std::vector<std::uint32_t> stamp_;
  std::vector<int> crossed_;       // triangles a-b crosses
  std::vector<int> left_, right_;  // chain vertices, from a to the end vertex
  std::vector<Range> ranges_;      // work list of triangulate_chain
  std::vector<int> new_triangles_;
  std::unordered_map<std::uint64_t, Outside> boundary_;  // (from, to) of the cavity's rim
  std::unordered_map<std::uint64_t, Handle> pending_;    // new edges still without a twin
};

}  // namespace tetmesh::plc::cdt2d
