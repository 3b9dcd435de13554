// The triangles of every PLC facet, as the intersection test (-d, and every -p run) needs them.
#pragma once

#include <vector>

#include "plc/intersections.h"
#include "plc/plc.h"
#include "plc/triangulate_2d.h"

namespace tetmesh::plc {

// A facet as triangulate_2d's input: its vertices (sorted ids), projected along its drop axis,
// its polygons' edges (a 2-corner polygon is one edge) and its hole points.
struct FacetGraph {
  std::vector<int> verts;  // graph vertex i is PLC vertex verts[i]
  Graph2d graph;
};
FacetGraph facet_graph(const Plc& plc, const PlcFacet& facet);

// Each facet triangulated in its plane's projection (triangulate_2d) with its polygons' edges
// as constraints and its hole points; isolated points and internal segments included.
std::vector<FacetTriangle> facet_triangles(const Plc& plc);

}  // namespace tetmesh::plc
