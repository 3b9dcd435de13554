// Conversion between Python objects and tetmesh::MeshData.
//
// Python side: a dict of numpy arrays (the fields of tetmesh.Mesh), 0-based indices:
//   points (n,3) float, point_attributes (n,a), point_markers (n,), tets (t,4|10),
//   tet_attributes (t,k), tet_volumes (t,), neighbors (t,4), faces (f,3), face_markers (f,),
//   edges (e,2), edge_markers (e,), holes (h,3), regions (r,5) or (r,4),
//   facets (list of facets, each a list of polygons, each a list of point indices),
//   triangles (m,k) int (k-gon facets of one polygon each, the fast path for big surfaces),
//   facet_markers (m,), facet_holes (list, per facet an (h,3) array), first_number (int),
//   facet_sources (None, or {"file": str, "places": (m,) int64, "bytes": bool}: where each
//   facet was read, MeshData::facet_sources, for messages naming file:line).
// Missing keys and None values are empty fields. Shapes and dtypes are checked here
// (ValueError / TypeError naming the field); the contents (indices in range, finite numbers)
// are the library's to judge, as for any in-memory input.
#pragma once

#include <pybind11/pybind11.h>

#include "tetmesh/mesh_data.h"

namespace tetmesh::python {

namespace py = pybind11;

MeshData mesh_from_dict(const py::dict& fields);

// Moves the arrays out of `m` into numpy arrays (no copy of the big ones).
py::dict mesh_to_dict(MeshData&& m);

}  // namespace tetmesh::python
