// tetmesh::MeshData — input and output of tetrahedralize(), mirroring TetGen's tetgenio.
//
// Conventions (read these once):
//  * Every index stored in a MeshData is 0-based, whatever the file used. `first_number`
//    records the numbering of the source files (0 or 1); writers number from first_number
//    unless -z asks for 0. The tetgenio compatibility layer converts at its boundary.
//  * Flat arrays, one meaning per array, sizes given below with n = number of items:
//      points            3n doubles (x, y, z)            point_attributes  n * num_point_attributes
//      point_markers     n ints, or empty (no markers)
//      tets              n * corners_per_tet (4, or 10 with -o2: corners, then the mid-edge
//                        nodes in Debian tetgen 1.5's order, output/edges.h kSecondOrderEdges)
//      tet_attributes    n * num_tet_attributes            tet_volumes   n or empty (.vol)
//      neighbors         4n ints, neighbour i opposite corner i, -1 on the boundary
//      trifaces          3n ints, triface_markers n ints or empty
//      edges             2n ints, edge_markers n ints or empty
//      holes             3n doubles (volume hole points)
//      regions           5n doubles: x, y, z, attribute, max volume (negative = none)
//      facet_constraints 2n doubles: facet marker, max area              (.var)
//      segment_constraints 3n doubles: point a, point b (0-based), max length (.var)
//  * A facet is a list of polygons (each a list of point indices, 1 or 2 corners allowed for
//    isolated points and segments) and a list of facet hole points (3 doubles each).
//  * facet_sources says where each facet was read from, so that errors about a facet name its
//    place ("bar.poly:23: facet 5 is not planar ..."). The readers fill it; it is empty for
//    facets built in memory, whose messages then name the facet only.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tetmesh {

struct Facet {
  std::vector<std::vector<int>> polygons;
  std::vector<double> holes;  // 3 per hole point
};

// Where the facets came from: the file and, per facet, the line of its record (text formats)
// or the byte offset of its record (binary formats), as the readers' own messages name them.
struct FacetSources {
  std::string file;               // empty: unknown
  std::vector<long long> places;  // one per facet, or empty
  bool bytes = false;             // places are byte offsets, not lines

  // "bar.poly:23" or "bar.stl: byte 684" for facet f (0-based); "" when unknown.
  std::string place(std::size_t f) const {
    if (file.empty() || f >= places.size()) return "";
    return file + (bytes ? ": byte " : ":") + std::to_string(places[f]);
  }
  void clear() {
    file.clear();
    places.clear();
    bytes = false;
  }
};

struct MeshData {
  int first_number = 0;

  std::vector<double> points;
  int num_point_attributes = 0;
  std::vector<double> point_attributes;
  std::vector<int> point_markers;

  // Points to insert with -i (read from xxx-a.node).
  std::vector<double> add_points;
  int num_add_point_attributes = 0;
  std::vector<double> add_point_attributes;

  std::vector<int> tets;
  int corners_per_tet = 4;
  int num_tet_attributes = 0;
  std::vector<double> tet_attributes;
  std::vector<double> tet_volumes;
  std::vector<int> neighbors;

  std::vector<Facet> facets;
  std::vector<int> facet_markers;  // one per facet, or empty
  FacetSources facet_sources;      // where each facet was read (see above), or empty
  std::vector<double> holes;
  std::vector<double> regions;
  std::vector<double> facet_constraints;
  std::vector<double> segment_constraints;

  std::vector<int> trifaces;
  std::vector<int> triface_markers;
  std::vector<int> edges;
  std::vector<int> edge_markers;

  std::size_t num_points() const { return points.size() / 3; }
  std::size_t num_tets() const { return corners_per_tet > 0 ? tets.size() / corners_per_tet : 0; }
  std::size_t num_trifaces() const { return trifaces.size() / 3; }
  std::size_t num_edges() const { return edges.size() / 2; }
  std::size_t num_regions() const { return regions.size() / 5; }
  std::size_t num_holes() const { return holes.size() / 3; }
};

}  // namespace tetmesh
