// Filling a small polyhedron with tets from its own corners (-Y, remove_boundary_vertex.h): the
// polyhedron is a closed set of triangles, each oriented towards the inside (a tet built on a
// face and an apex inside is positive).
//  - A cone from one corner: every face without that corner, with the corner as apex.
//  - An ear: two faces meeting at an edge a-b, (a, b, c) and (b, a, d), closed by the tet
//    a-b-c-d when that tet is positive and nothing else of the polyhedron touches it (no other
//    corner in it, no edge through its two new faces, no face crossed by its new edge c-d).
//    Peeling it off leaves a smaller polyhedron. Flat pockets, where two faces almost coincide
//    and no single point sees the whole polyhedron, are peeled this way.
// Every decision is an exact orientation sign on the double coordinates.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "cdt/cdt_mesh.h"

namespace tetmesh::cdt {

using FillTri = std::array<VertexId, 3>;
using FillTet = std::array<VertexId, 4>;

// Shape of a tet in doubles (descriptive only): 6V / (sum of squared edges)^(3/2).
double tet_shape(const double* const* q);
double tet_shape(const CdtMesh& mesh, const FillTet& t);

// The best shaped cone (largest worst shape) from a corner of `faces`, appended to `out`;
// false (out unchanged) when no corner sees every face it is not on.
bool fill_by_corner_cone(const CdtMesh& mesh, const std::vector<FillTri>& faces,
                         std::vector<FillTet>& out);

// Peels the valid ear with the smallest angle at its edge: appends its tet to `out` and
// replaces its two faces in `faces` by the tet's other two (a face that meets its reverse
// cancels). False when no ear is valid.
bool peel_ear(const CdtMesh& mesh, std::vector<FillTri>& faces, std::vector<FillTet>& out);

// peel_ear() again and again on one polyhedron, with the same ears in the same order: its
// faces, edges, corners and candidate ears are updated after each peel instead of rebuilt, and
// an ear found invalid is not tested again while what made it invalid (a corner inside its tet,
// an edge or face in its way) is still there.
class EarPeeler {
 public:
  EarPeeler(const CdtMesh& mesh, const std::vector<FillTri>& faces);
  ~EarPeeler();
  EarPeeler(const EarPeeler&) = delete;
  EarPeeler& operator=(const EarPeeler&) = delete;
  bool peel(std::vector<FillTet>& out);
  // fill_by_corner_cone() on what is left (the same cone); a corner that a face left does not
  // see is not tested again until that face is peeled.
  bool cone(std::vector<FillTet>& out);
  bool empty() const;
  std::vector<FillTri> faces() const;  // what is left, in peel_ear()'s order

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Corner cones, peeling ears while none fits (at most `max_ears`); appends the tets and
// returns true when the whole polyhedron is filled.
bool fill_by_ears_and_cone(const CdtMesh& mesh, std::vector<FillTri> faces, int max_ears,
                           std::vector<FillTet>& out);

}  // namespace tetmesh::cdt
