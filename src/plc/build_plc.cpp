// build_plc: from the facets a reader filled to the checked PLC of plc.h.
//
// Order matters for the messages: indices and repeats first (they make the later geometry
// meaningless), then each polygon's area, then the facet's plane and flatness (which fix the
// projection), then simplicity in that projection. Splitting edges at vertices comes last, on
// facets that are final (nearly planar ones already replaced by their triangles).
#include <algorithm>
#include <string>
#include <utility>

#include "plc/ear_clipping.h"
#include "plc/facet_plane.h"
#include "plc/merge_points.h"
#include "plc/plc.h"
#include "plc/plc_segments.h"
#include "plc/plc_text.h"
#include "plc/polygon_checks.h"
#include "plc/projection.h"
#include "plc/split_segments.h"
#include "tetmesh/error.h"

namespace tetmesh::plc {
namespace {

std::string point_list(const std::array<int, 3>& plane, const MergedPoints& merged,
                       int first_number) {
  std::string list;
  for (int v : plane)
    list += (list.empty() ? "" : " ") + std::to_string(merged.input_of_vertex[v] + first_number);
  return list;
}

// A facet planar only within the tolerance becomes its polygon's triangles, each exactly
// planar. Only a facet that is one polygon can be cut so: with holes, isolated points,
// segments or several polygons its triangles would have to come from a facet triangulation.
void replace_by_triangles(const std::vector<double>& points, const PlcFacet& facet,
                          int first_number, const std::string& why, std::vector<PlcFacet>& out) {
  const std::string name = facet_name(facet.input_facet, first_number);
  if (facet.polygons.size() != 1 || facet.polygons[0].size() < 3 || !facet.holes.empty())
    throw Error(ErrorKind::Input, name + " is only nearly planar (" + why +
                                      ") and is not a single polygon; make it exactly planar");
  std::vector<std::array<int, 3>> triangles = ear_clip(points, facet.polygons[0], facet.drop_axis);
  if (triangles.empty())
    throw Error(ErrorKind::Input,
                name + " is only nearly planar (" + why + ") and cannot be cut into triangles");
  for (const auto& t : triangles) {
    PlcFacet piece;
    piece.polygons = {{t[0], t[1], t[2]}};
    piece.marker = facet.marker;
    piece.input_facet = facet.input_facet;
    piece.plane = t;
    const double* p = points.data();
    piece.drop_axis = projection_axis(p + 3 * std::size_t(t[0]), p + 3 * std::size_t(t[1]),
                                      p + 3 * std::size_t(t[2]));
    out.push_back(std::move(piece));
  }
}

}  // namespace

Plc build_plc(const MeshData& in, const Options& options) {
  const int first = in.first_number;
  MergedPoints merged = merge_points(in.points, first);
  Plc plc;
  plc.first_number = first;
  plc.points = std::move(merged.points);
  plc.duplicate_points = merged.duplicates;
  plc.holes = in.holes;
  plc.regions = in.regions;

  for (std::size_t fi = 0; fi < in.facets.size(); ++fi) {
    const int f = static_cast<int>(fi);
    const Facet& input = in.facets[fi];
    if (input.polygons.empty())
      throw Error(ErrorKind::Input, facet_name(f, first) + " has no polygons");
    PlcFacet facet;
    facet.input_facet = f;
    facet.marker = fi < in.facet_markers.size() ? in.facet_markers[fi] : 0;
    facet.holes = input.holes;
    for (std::size_t p = 0; p < input.polygons.size(); ++p) {
      PolygonRef ref{f, static_cast<int>(p), first};
      facet.polygons.push_back(polygon_vertices(input.polygons[p], merged, ref));
      check_polygon_area(plc.points, facet.polygons.back(), ref);
    }

    std::vector<int> vertices;  // the facet's vertices, first corner first (find_facet_plane)
    for (const auto& polygon : facet.polygons)
      vertices.insert(vertices.end(), polygon.begin(), polygon.end());
    std::sort(vertices.begin() + 1, vertices.end());
    vertices.erase(std::unique(vertices.begin() + 1, vertices.end()), vertices.end());
    vertices.erase(std::remove(vertices.begin() + 1, vertices.end(), vertices[0]), vertices.end());
    FacetPlane plane;
    if (!find_facet_plane(plc.points, vertices, plane))
      throw Error(ErrorKind::Input,
                  facet_name(f, first) + " spans no plane: its points are collinear");
    facet.plane = plane.plane;
    facet.drop_axis = plane.drop_axis;

    Flatness flat = facet_flatness(plc.points, vertices, plane);
    std::string why;
    if (!flat.exact) {
      std::string point = std::to_string(merged.input_of_vertex[flat.worst_vertex] + first);
      if (!(flat.worst_ratio <= options.tolerance))
        throw Error(ErrorKind::Input, facet_name(f, first) + " is not planar: point " + point +
                                          " is off the plane of points " +
                                          point_list(plane.plane, merged, first) +
                                          " (relative distance " + short_number(flat.worst_ratio) +
                                          " > tolerance " + short_number(options.tolerance) + ")");
      why = "point " + point + " off by " + short_number(flat.worst_ratio) + " <= tolerance " +
            short_number(options.tolerance);
    }
    for (std::size_t p = 0; p < facet.polygons.size(); ++p)
      check_polygon_simple(plc.points, facet.polygons[p], facet.drop_axis, merged,
                           PolygonRef{f, static_cast<int>(p), first});
    if (flat.exact)
      plc.facets.push_back(std::move(facet));
    else
      replace_by_triangles(plc.points, facet, first, why, plc.facets);
  }

  split_edges_at_vertices(plc.points, plc.facets);
  plc.segments = collect_segments(plc.facets);
  plc.vertex_of_input = std::move(merged.vertex_of_input);
  plc.input_of_vertex = std::move(merged.input_of_vertex);
  return plc;
}

}  // namespace tetmesh::plc
