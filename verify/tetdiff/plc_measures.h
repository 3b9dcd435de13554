// What tetdiff compares between two meshes of one PLC (-p): their tets need not match
// (Steiner points and non-unique CDTs differ), but the domain they fill must.
#pragma once

#include <map>

#include "exact_volume.h"
#include "tetmesh/mesh_data.h"

namespace tetdiff {

struct PlcMeasures {
  Volumes volumes;               // total, and per region attribute when the tets carry one
  long long steiner_points = 0;  // used vertices at no input point's coordinates
  long long regions = -1;        // tets connected without crossing a listed .face; -1: no .face
  bool have_markers = false;     // the .face has a marker column
  std::map<int, long double> marker_area;  // .face area per boundary marker
  long long marker_faces = 0;              // .face faces
  long long holes_filled = -1;  // hole points inside tets (the verifier's holes check); -1: not run
};

// Measures `mesh` (indices valid: check first) against the PLC `input` it was made from.
// `subfaces`: the .face lists the faces on facets only (not -f's every face), so it bounds the
// regions and its markers and areas mean something; otherwise regions and markers stay unset.
PlcMeasures measure_plc_mesh(const tetmesh::MeshData& mesh, const tetmesh::MeshData& input,
                             bool subfaces);

}  // namespace tetdiff
