// The cavity of a missing region R (cavity_recovery.cpp): the tets whose interior meets R's
// interior, which the recovery replaces, and the questions asked about them.
//
// R's boundary edges are mesh edges, so such a tet has an edge crossing a subface of R (and
// its cut by R lies inside R): the cavity is collected from the tets around R's vertices and
// grown across faces while tets keep crossing. A part whose fill lacks a boundary face grows
// by the tet behind it (enlarge).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <unordered_set>
#include <vector>

#include "cdt/cavity_fill.h"
#include "cdt/cavity_region.h"
#include "cdt/cdt_mesh.h"

namespace tetmesh::cdt {

struct Cavity {
  std::vector<TetId> tets;  // in the order they were found
  std::unordered_set<TetId> members;
  bool contains(TetId t) const { return members.count(t) > 0; }
  void add(TetId t) {
    tets.push_back(t);
    members.insert(t);
  }
};

// The tets with an edge that crosses a subface of R (strictly from one side of its plane to
// the other, through the closed triangle); empty when there are more than max_tets.
std::optional<Cavity> collect_cavity(const CdtMesh& mesh, const MissingRegion& region,
                                     std::size_t max_tets);

// Where no tet crosses R, the mesh covers R with faces of its own (a triangulation of
// cocircular points other than the facet's): the faces on R that no cavity tet has, upward.
std::vector<Triple> mesh_faces_on_region(const CdtMesh& mesh, const MissingRegion& region,
                                         const Cavity& cavity);

// The cavity's boundary split by R into the part above the facet ([0]) and the part below
// ([1]).
struct CavityParts {
  std::vector<Triple> boundary[2];     // the part's boundary faces, from the cavity's tets (inward)
  std::vector<FaceHandle> behind[2];   // each such face's handle on its cavity tet
  std::vector<VertexId> vertices[2];   // the part's vertices, R's included, sorted
  VertexId apex[2] = {-1, -1};         // the part's only vertex off R, if it has just one
};
// Empty when the cavity cannot be split: a vertex off R on the plane, a marked face inside
// (it would be lost), or a boundary face with vertices on both sides.
std::optional<CavityParts> split_cavity(const CdtMesh& mesh, const Cavity& cavity,
                                        const MissingRegion& region);

// Adds to a part the tet behind each boundary face its fill lacks. False (give up) when there
// is none to add, or such a face is marked or on the hull, or the tet behind reaches the other
// side of the plane.
bool enlarge_cavity(const CdtMesh& mesh, const CavityParts& parts, const CavityFill fill[2],
                    const MissingRegion& region, Cavity& cavity);

// True when replacing the cavity's tets by `fresh` keeps every vertex and subsegment they
// have (marked faces inside were refused by split_cavity; boundary faces keep theirs).
bool keeps_everything(const CdtMesh& mesh, const Cavity& cavity,
                      const std::vector<std::array<VertexId, 4>>& fresh,
                      const std::unordered_set<std::uint64_t>& subsegments);

}  // namespace tetmesh::cdt
