// build_plc: from the facets a reader filled to the checked PLC of plc.h.
//
// Order matters for the messages: indices and repeats first (they make the later geometry
// meaningless), then each polygon's area, then the facet's plane and flatness (which fix the
// projection), then simplicity in that projection. Splitting edges at vertices comes last, on
// facets that are final (nearly planar ones already replaced by their triangles).
#include <algorithm>
#include <string>
#include <utility>

#include "plc/facet_plane.h"
#include "plc/merge_points.h"
#include "plc/nearly_planar.h"
#include "plc/plc.h"
#include "plc/plc_segments.h"
#include "plc/plc_text.h"
#include "plc/polygon_checks.h"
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
  plc.sources = in.facet_sources;

  for (std::size_t fi = 0; fi < in.facets.size(); ++fi) {
    const int f = static_cast<int>(fi);
    const Facet& input = in.facets[fi];
    // Messages about this facet: "bar.poly:23: facet 5 ..." (only built on failure).
    auto named = [&] { return facet_lead(plc.sources, f) + facet_name(f, first); };
    if (input.polygons.empty()) throw Error(ErrorKind::Input, named() + " has no polygons");
    PlcFacet facet;
    facet.input_facet = f;
    facet.marker = fi < in.facet_markers.size() ? in.facet_markers[fi] : 0;
    facet.holes = input.holes;
    for (std::size_t p = 0; p < input.polygons.size(); ++p) {
      PolygonRef ref{f, static_cast<int>(p), first, &plc.sources};
      facet.polygons.push_back(polygon_vertices(input.polygons[p], merged, ref));
      check_polygon_area(plc.points, facet.polygons.back(), ref);
    }

    const std::vector<int> vertices = facet_vertices(facet.polygons);
    FacetPlane plane;
    if (!find_facet_plane(plc.points, vertices, plane))
      throw Error(ErrorKind::Input, named() + " spans no plane: its points are collinear");
    facet.plane = plane.plane;
    facet.drop_axis = plane.drop_axis;

    Flatness flat = facet_flatness(plc.points, vertices, plane);
    std::string why;
    if (!flat.exact) {
      std::string point = std::to_string(merged.input_of_vertex[flat.worst_vertex] + first);
      if (!(flat.worst_ratio <= options.tolerance))
        throw Error(ErrorKind::Input, named() + " is not planar: point " + point +
                                          " is off the plane of points " +
                                          point_list(plane.plane, merged, first) +
                                          " (relative distance " + short_number(flat.worst_ratio) +
                                          " > tolerance " + short_number(options.tolerance) + ")");
      why = "point " + point + " off by " + short_number(flat.worst_ratio) + " <= tolerance " +
            short_number(options.tolerance);
    }
    for (std::size_t p = 0; p < facet.polygons.size(); ++p)
      check_polygon_simple(plc.points, facet.polygons[p], facet.drop_axis, merged,
                           PolygonRef{f, static_cast<int>(p), first, &plc.sources});
    if (flat.exact)
      plc.facets.push_back(std::move(facet));
    else
      replace_by_triangles(plc, facet, merged, why, plc.facets);
  }

  split_edges_at_vertices(plc.points, plc.facets);
  plc.segments = collect_segments(plc.facets);
  plc.vertex_of_input = std::move(merged.vertex_of_input);
  plc.input_of_vertex = std::move(merged.input_of_vertex);
  return plc;
}

}  // namespace tetmesh::plc
