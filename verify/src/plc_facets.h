// What the PLC checks share: the input's facets as exact regions, the mesh vertex at every
// input point, and which facet (if any) each mesh face lies on. Built once by Context::plc().
#pragma once

#include <array>
#include <vector>

#include "facet_region.h"
#include "plc_domain.h"

namespace tetverify {

class Context;

constexpr int kNoFacet = -1;

struct PlcFacets {
  std::vector<int> input_vertex;              // per input point: mesh vertex there, or -1
  // Steiner points: mesh vertices at no input point (exact coordinates). A Steiner point (or,
  // with a tolerance, any point) counts as on a facet or segment within `bound` of it.
  std::vector<char> steiner;  // per mesh vertex
  long long num_steiner = 0;
  double scale = 0;         // largest |coordinate| of the input points' bounding box
  double scale_ulp = 0;     // one ulp of scale: offsets are reported in these units
  double bound = 0;         // steiner_ulps ulps of scale, or tolerance * box diagonal
  bool tolerant = false;    // VerifyRequest::tolerance > 0
  struct Offset {
    double distance = 0;
    int vertex = -1, item = -1;  // the mesh vertex and its facet or segment index
  };
  Offset facet_offset, segment_offset;  // the largest offsets found on faces / chains
  // Boundary faces on no facet whose Steiner corners lie too far from the facet holding the
  // face's other corners (vertex, facet, rounded distance): the points to name.
  struct Stray {
    int vertex, facet;
    double distance;
  };
  std::vector<Stray> stray;
  std::vector<double> covered_area;  // per facet: area of the faces on it (rounded, 3D)
  std::vector<double> perimeter;     // per facet: length of its polygon edges
  std::vector<char> inexact;         // per facet: a face on it has a corner off its plane or
                                     // a Steiner corner (areas may differ within the bound)
  // With a tolerance: facets merged by the mesher (their shared segment is not in the mesh and
  // they are coplanar within the bound); per facet its group's smallest facet, and the groups.
  std::vector<int> merge_group;
  std::vector<std::vector<int>> merged;
  std::vector<exact::FacetRegion> regions;    // per facet
  std::vector<std::array<double, 6>> bbox;    // per facet: min xyz, max xyz of its points
  // Per face incidence tf (both sides of a face): the facet whose region contains the face
  // (its three corners on the plane, its centroid inside the region), or kNoFacet.
  std::vector<int> face_facet;
  // Per facet: one incidence of every mesh face on it.
  std::vector<std::vector<int>> facet_faces;
  // The PLC's domain from the facets alone (plc_domain.h); problem set when not computable.
  exact::PlcDomain domain;
  long long facet_triangles = 0;
  // Per facet: 1 when no mesh face lies on it and the facet borders no cell of the domain
  // (from `domain`; when that is not computable: no tet meets the facet). TetGen drops such
  // facets (in holes, outside the domain); their segments are not meshed.
  std::vector<char> outside;
  // Faces on a facet's plane whose centroid lies on a polygon edge or facet point: they cross
  // a segment of that facet. (incidence, facet)
  std::vector<std::array<int, 2>> straddling;

  // Every polygon edge of every facet (2-corner polygons are one edge), as input point ids,
  // with the mesh vertices along it from a to b when mesh edges cover it exactly.
  struct Segment {
    int facet, a, b;
    std::vector<int> chain;  // empty: not covered
    int stuck = -1;          // where the walk along it stopped (mesh vertex), or -1
    bool merged = false;     // (tolerance) not covered: it lies between two merged facets
  };
  std::vector<Segment> segments;

  // Per tet: its region, the component of tets connected across faces that lie on no facet
  // (numbered in order of the first tet); -1 for tets that are not positive.
  std::vector<int> component;
  int num_components = 0;
  // Per input region point / hole point: the positive tets whose closure contains it.
  std::vector<std::vector<int>> region_tets, hole_tets;

  bool is_constraint(int tf) const { return face_facet[tf] != kNoFacet; }
};

// Requires valid indices (Context::indices_ok).
PlcFacets build_plc_facets(Context& ctx);

}  // namespace tetverify
