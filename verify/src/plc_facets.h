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
  double rounding_bound = 0;  // steiner_ulps ulps of scale, with a tolerance or without
  bool tolerant = false;    // VerifyRequest::tolerance > 0
  // Per facet (with a tolerance): how far a point of a face on it may be off its plane. The
  // bound, or for a facet accepted by the v / l^3 rule whose points lie farther off, that
  // distance plus the bound: any surface through its points (tetmesh -T cuts it into
  // triangles of them) lies within their largest distance, and Steiner points on it within
  // the bound more.
  std::vector<double> facet_bound;
  double bound_of(int f) const {
    return f >= 0 && static_cast<std::size_t>(f) < facet_bound.size() ? facet_bound[f] : bound;
  }
  // Facet f is planar only by the v / l^3 rule, its points farther off than the bound.
  bool bent(int f) const { return bound_of(f) > bound; }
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
  // Exactly coplanar facets merged as tetmesh -p and TetGen without -M do (plc_coplanar.h,
  // VerifyRequest::merge_coplanar): per facet the index of its group, or -1; the groups
  // (members in increasing order, at least two); per group the region of the members' union
  // (the edges between members are not its constraints), and the length of its border.
  std::vector<int> coplanar_group;
  std::vector<std::vector<int>> coplanar_groups;
  std::vector<exact::FacetRegion> group_regions;
  std::vector<double> group_perimeter;
  // The edges between members (distinct input point ids, smaller first), sorted: not segments.
  std::vector<std::array<int, 2>> dropped_edges;
  // Per facet its group's smallest facet (exact groups, joined with a tolerance by the
  // mesher's merges of nearly coplanar facets); the tolerance groups of more than one exact
  // group or facet (their shared segment is not in the mesh and they are coplanar within the
  // bound).
  std::vector<int> merge_group;
  std::vector<std::vector<int>> merged;
  std::vector<exact::FacetRegion> regions;    // per facet
  std::vector<std::array<double, 6>> bbox;    // per facet: min xyz, max xyz of its points
  // Per face incidence tf (both sides of a face): the facet whose region contains the face
  // (its three corners on the plane, its centroid inside the region), or kNoFacet.
  std::vector<int> face_facet;
  // Per facet: one incidence of every mesh face on it (all faces of an exact group are listed
  // at its smallest facet, and add their area to its group region).
  std::vector<std::vector<int>> facet_faces;
  // Faces on a facet that do not add to its covered area: the tet on the side its normal
  // points to has all four corners on the facet (within the Steiner bound). Rounded Steiner
  // points make such slivers; their faces lie over the same part of the facet twice.
  long long faces_over_flat_tets = 0;
  // Per tet: 1 for such a sliver. It is no region of its own: the flood fill below takes it
  // into the first region that reaches it, across a facet face or not.
  std::vector<char> flat_on_facet;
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
    bool dropped = false;    // an edge between two members of an exact coplanar group
  };
  std::vector<Segment> segments;

  // Per tet: its region, the component of tets connected across faces that lie on no facet
  // (numbered in order of the first tet; slivers flat on a facet join a neighbour's);
  // -1 for tets that are not positive.
  std::vector<int> component;
  int num_components = 0;
  // Per input region point / hole point: the positive tets whose closure contains it.
  std::vector<std::vector<int>> region_tets, hole_tets;

  bool is_constraint(int tf) const { return face_facet[tf] != kNoFacet; }
  // The region faces on facet f are located in and counted on: its group's, or its own.
  exact::FacetRegion& holder(int f) {
    return coplanar_group[f] >= 0 ? group_regions[coplanar_group[f]] : regions[f];
  }
  // The facet that stands for f's exact group (its smallest member), or f.
  int group_front(int f) const {
    return coplanar_group[f] >= 0 ? coplanar_groups[coplanar_group[f]].front() : f;
  }
};

// Requires valid indices (Context::indices_ok).
PlcFacets build_plc_facets(Context& ctx);

}  // namespace tetverify
