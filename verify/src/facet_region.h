// The region of one PLC facet, built exactly with CGAL behind a CGAL-free interface
// (cgal_facet_region.cpp).
//
// A TetGen facet is a set of coplanar polygons (closed chains; 2 corners: a segment, 1: an
// isolated point) and facet hole points. Its region is what TetGen meshes (manual 4.1.2):
// the constrained triangulation of all polygon edges, minus the triangles reachable from the
// outside or from a hole point without crossing a polygon edge. We compute it in 2D, projecting
// along the axis where the facet normal is largest: dropping a coordinate is exact and is
// injective on the plane, and it scales every area on the facet by the same factor, so areas
// are compared in projected coordinates without loss.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tetverify::exact {

class FacetRegion {
 public:
  // Decides which triangles of the constrained triangulation (as point ids into `xyz`) are
  // in the region, instead of the flood fill: used for the union of exactly coplanar facets
  // (plc_coplanar.h), whose enclosed openings no flood fill from the outside would find.
  using InsideTest = std::function<bool(const std::array<int, 3>&)>;

  // `xyz`: 3 doubles per point; `polygons`: point indices; `holes`: 3 doubles per hole point.
  // `planar_tolerance` > 0 (tetcheck --tolerance): the points need only lie within that
  // distance of the plane, which then goes through the facet's largest triangle of points
  // (first point, farthest point, largest area) rather than through its first three.
  // `planar_ratio` > 0: points farther off are still accepted when the facet passes tetmesh's
  // -T rule with T = planar_ratio (plc::facet_flatness: v / l^3 <= T for each point with
  // tetmesh's triangle of points; TetGen's rule, manual 3.2.7; tetmesh -T cuts such a facet
  // into triangles of its points). max_off_plane() then says how far off they are.
  // `inside` (optional): the region's triangles are those it accepts (no hole points then).
  FacetRegion(const std::vector<double>& xyz, const std::vector<std::vector<int>>& polygons,
              const std::vector<double>& holes, double planar_tolerance = 0,
              double planar_ratio = 0, const InsideTest* inside = nullptr);
  ~FacetRegion();
  FacetRegion(FacetRegion&&) noexcept;

  // Empty when the facet is usable; otherwise why not ("all points collinear",
  // "point 7 is not on the facet's plane").
  const std::string& problem() const;
  // Exactly on the facet's plane.
  bool on_plane(const double* p) const;
  // Exactly on the plane (distance 0), or `bound` > 0 and within it (exact comparison);
  // `distance` receives the rounded distance.
  bool near_plane(const double* p, double bound, double* distance) const;
  // Distance of p from the plane, rounded (for messages and choices, never for a verdict).
  double distance(const double* p) const;
  // Largest distance of a facet point from the plane (0 unless built with a tolerance).
  double max_off_plane() const;
  // Where the centroid of triangle (a, b, c), whose corners are on the plane, lies:
  // +1 inside the region, 0 on a polygon edge or at a facet point, -1 outside.
  int locate_centroid(const double* a, const double* b, const double* c) const;
  // The coordinate dropped by the projection (0, 1 or 2). Exactly coplanar facets share it.
  int axis() const;
  // Sign of the polygon's signed area in this region's projection (exact; `polygon` indexes
  // `xyz`): +1 counterclockwise, -1 clockwise, 0 degenerate. For a simple polygon the
  // interior lies left of each directed edge exactly when it is +1.
  int polygon_orientation(const std::vector<double>& xyz, const std::vector<int>& polygon) const;
  // Orientation of triangle (a, b, c) against the plane's (first three plane points), in the
  // projection, exactly: +1 its normal (right-hand rule) points the same way, -1 the other
  // way, 0 its projection is degenerate.
  int facing(const double* a, const double* b, const double* c) const;
  // Adds the triangle's area to the covered area (exact).
  void add_covering(const double* a, const double* b, const double* c);
  // Sign of (covered area - region area), exact; the doubles receive the rounded true areas.
  int compare_area(double* covered, double* region) const;
  // (covered area - region area), rounded once from the exact difference, in true area units.
  double area_difference() const;
  // The region's triangles as point indices into `xyz` (-1: a point CGAL constructed where two
  // polygon edges cross, which a valid PLC does not have).
  std::vector<std::array<int, 3>> region_triangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tetverify::exact
