// The piecewise linear complex (PLC) every -p run meshes, whatever file it came from.
//
// build_plc() turns a MeshData's points and facets (.poly, .smesh, .off, .ply, .stl, .mesh all
// read into the same fields) into this model and refuses what cannot be meshed. After it:
//  * vertices are distinct: exactly duplicated input points are merged into the first one
//    (vertex_of_input maps every input point to its vertex);
//  * every facet is exactly planar (orient3d of any four of its vertices is 0) and spans a
//    plane (it has three non-collinear vertices). A facet that is planar only within -T is
//    replaced by its triangles (nearly_planar.h: its polygons, holes, segments and points
//    triangulated together in its projection), each then a facet of its own with the same
//    marker and input facet;
//  * polygons have no repeated corner, no zero-length edge and no zero area (a polygon of 3 or
//    more corners); 1-corner polygons are isolated points in their facet, 2-corner ones
//    segments in their facet;
//  * no vertex lies inside a polygon edge: such a vertex became a corner of every polygon
//    using that edge (a 2-corner polygon became a chain of 2-corner polygons);
//  * segments are the distinct polygon edges (a < b), sorted; each lists the facets it bounds
//    or lies in.
// Throws Error{Input} (malformed: bad index, degenerate polygon, not planar within -T), naming
// the facet (numbered as in the file, from first_number) and the point, led by the facet's
// "file:line: " when MeshData::facet_sources knows it.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "tetmesh/mesh_data.h"
#include "tetmesh/options.h"

namespace tetmesh::plc {

struct PlcFacet {
  std::vector<std::vector<int>> polygons;  // vertex ids; 1 or 2 corners allowed
  std::vector<double> holes;               // 3 per facet hole point
  int marker = 0;                          // facet marker (0 when the input has none)
  int input_facet = 0;                     // index into MeshData::facets (0-based)
  // Three non-collinear vertices spanning the facet's plane, and the coordinate axis (0, 1, 2)
  // to drop when projecting the facet to 2D (the largest component of the plane's normal):
  // dropping a coordinate is exact, so 2D orientation on projected points is exact.
  std::array<int, 3> plane{};
  int drop_axis = 2;
  bool cut = false;  // a triangle of an input facet planar only within -T (nearly_planar.h)
};

struct Segment {
  int a = 0, b = 0;         // vertex ids, a < b
  std::vector<int> facets;  // facets whose polygons contain this edge
};

struct Plc {
  int first_number = 0;                // numbering of the input file, for messages
  std::vector<double> points;          // 3 per vertex
  std::vector<int> vertex_of_input;    // input point -> vertex
  std::vector<int> input_of_vertex;    // vertex -> first input point with its coordinates
  std::size_t duplicate_points = 0;    // input points merged into an earlier one
  std::vector<PlcFacet> facets;
  std::vector<Segment> segments;
  std::vector<double> holes;    // volume hole points, 3 each (MeshData::holes)
  std::vector<double> regions;  // 5 each (MeshData::regions)
  FacetSources sources;         // where each input facet was read, for messages (may be empty)

  std::size_t num_vertices() const { return points.size() / 3; }
  const double* point(int v) const { return points.data() + 3 * static_cast<std::size_t>(v); }
};

Plc build_plc(const MeshData& in, const Options& options);

}  // namespace tetmesh::plc
