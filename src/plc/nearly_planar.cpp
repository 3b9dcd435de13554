#include "plc/nearly_planar.h"

#include <algorithm>
#include <array>
#include <set>
#include <utility>

#include "plc/facet_triangles.h"
#include "plc/plc_text.h"
#include "plc/projection.h"
#include "plc/triangulate_2d.h"
#include "tetmesh/error.h"

namespace tetmesh::plc {
namespace {

using Edge = std::pair<int, int>;

Edge edge_of(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// The triangles (PLC vertex ids) of the facet's polygons, holes and lower-dimensional parts,
// triangulated together in its projection. `refuse` throws with the facet's name.
template <class Refuse>
std::vector<std::array<int, 3>> triangulate_together(const Plc& plc, const PlcFacet& facet,
                                                     const MergedPoints& merged,
                                                     const Refuse& refuse) {
  const FacetGraph g = facet_graph(plc, facet);
  std::vector<int> local;
  try {
    local = triangulate_2d(g.graph);
  } catch (const Error&) {
    // Crossing edges or coincident points in the projection: each polygon was found simple
    // there, so two of them cross or touch (or two points differ only along the dropped axis).
    refuse("its polygons cross or touch each other in its projection");
  }
  std::vector<std::array<int, 3>> triangles;
  std::set<Edge> edges;
  for (std::size_t i = 0; i + 2 < local.size(); i += 3) {
    std::array<int, 3> t;
    for (int k = 0; k < 3; ++k) t[k] = g.verts[static_cast<std::size_t>(local[i + k])];
    for (int k = 0; k < 3; ++k) edges.insert(edge_of(t[k], t[(k + 1) % 3]));
    triangles.push_back(t);
  }
  if (triangles.empty()) return triangles;

  const int first = plc.first_number;
  auto number = [&](int v) {
    return std::to_string(merged.input_of_vertex[static_cast<std::size_t>(v)] + first);
  };
  const int axis = facet.drop_axis;
  // Every polygon edge must be a chain of triangle edges through points on it in space: a
  // point on it only in the projection would bend the facet's boundary away from the
  // neighbouring facet sharing the edge.
  auto check_edge = [&](int a, int b) {
    if (edges.count(edge_of(a, b))) return;
    const double* pa = plc.point(a);
    const double* pb = plc.point(b);
    const Point2 qa = drop_axis(pa, axis), qb = drop_axis(pb, axis);
    const int k = qa[0] != qb[0] ? 0 : 1;  // a projected coordinate along which a and b differ
    std::vector<std::pair<double, int>> on_edge;
    for (int v : g.verts) {
      const double* p = plc.point(v);
      const Point2 q = drop_axis(p, axis);
      if (v == a || v == b || predicates::orient2d(qa.data(), qb.data(), q.data()) != 0) continue;
      if (!((qa[k] < q[k] && q[k] < qb[k]) || (qb[k] < q[k] && q[k] < qa[k]))) continue;
      if (!collinear_3d(pa, pb, p))
        refuse("point " + number(v) + " lies on its edge " + number(a) + "-" + number(b) +
               " in its projection but not in space");
      on_edge.push_back({q[k], v});
    }
    std::sort(on_edge.begin(), on_edge.end());
    if (qa[k] > qb[k]) std::reverse(on_edge.begin(), on_edge.end());
    int from = a;
    on_edge.push_back({0, b});
    for (const auto& [position, v] : on_edge) {
      if (!edges.count(edge_of(from, v)))
        refuse("its edge " + number(a) + "-" + number(b) +
               " is outside its polygons or in a hole, so no triangle has it");
      from = v;
    }
  };
  for (const auto& polygon : facet.polygons) {
    const std::size_t n = polygon.size();
    if (n < 2) continue;
    for (std::size_t i = 0; i < (n == 2 ? 1 : n); ++i) check_edge(polygon[i], polygon[(i + 1) % n]);
  }
  return triangles;
}

}  // namespace

void replace_by_triangles(const Plc& plc, const PlcFacet& facet, const MergedPoints& merged,
                          const std::string& why, std::vector<PlcFacet>& out) {
  const std::string lead =
      facet_lead(plc.sources, facet.input_facet) + facet_name(facet.input_facet, plc.first_number) +
      " is only nearly planar (" + why + ")";
  auto refuse = [&](const std::string& what) {
    throw Error(ErrorKind::Input, lead + " and cannot be cut into triangles: " + what +
                                      "; make it exactly planar");
  };
  const std::vector<std::array<int, 3>> triangles = triangulate_together(plc, facet, merged, refuse);
  if (triangles.empty()) refuse("no triangle is left");
  for (const auto& t : triangles) {
    PlcFacet piece;
    piece.polygons = {{t[0], t[1], t[2]}};
    piece.marker = facet.marker;
    piece.input_facet = facet.input_facet;
    piece.plane = t;
    piece.drop_axis = projection_axis(plc.point(t[0]), plc.point(t[1]), plc.point(t[2]));
    piece.cut = true;
    out.push_back(std::move(piece));
  }
}

std::vector<int> cut_facets(const Plc& plc) {
  std::vector<int> facets;
  for (const PlcFacet& f : plc.facets)
    if (f.cut && (facets.empty() || facets.back() != f.input_facet)) facets.push_back(f.input_facet);
  return facets;
}

MeshData with_cut_facets(const MeshData& in, const Plc& plc) {
  MeshData out = in;
  std::vector<char> placed(in.facets.size(), 0);
  for (const PlcFacet& f : plc.facets) {
    if (!f.cut) continue;
    Facet triangle;
    triangle.polygons.emplace_back();
    for (int v : f.polygons[0])
      triangle.polygons[0].push_back(plc.input_of_vertex[static_cast<std::size_t>(v)]);
    const std::size_t slot = static_cast<std::size_t>(f.input_facet);
    if (!placed[slot]) {
      placed[slot] = 1;
      out.facets[slot] = std::move(triangle);
      continue;
    }
    out.facets.push_back(std::move(triangle));
    if (!in.facet_markers.empty()) out.facet_markers.push_back(in.facet_markers[slot]);
    if (in.facet_sources.places.size() == in.facets.size())
      out.facet_sources.places.push_back(in.facet_sources.places[slot]);
  }
  return out;
}

}  // namespace tetmesh::plc
