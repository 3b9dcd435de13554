#include "plc/polygon_checks.h"

#include <algorithm>
#include <string>
#include <utility>

#include "plc/box_tree.h"
#include "plc/plc_text.h"
#include "plc/projection.h"
#include "tetmesh/error.h"

namespace tetmesh::plc {
namespace {

[[noreturn]] void refuse(const PolygonRef& ref, const std::string& what) {
  const std::string lead = ref.sources ? facet_lead(*ref.sources, ref.facet) : "";
  throw Error(ErrorKind::Input,
              lead + polygon_name(ref.facet, ref.polygon, ref.first_number) + what);
}

std::string point_number(int input, const PolygonRef& ref) {
  return std::to_string(input + ref.first_number);
}

std::string vertex_number(int vertex, const MergedPoints& merged, const PolygonRef& ref) {
  return point_number(merged.input_of_vertex[vertex], ref);
}

bool strictly_between_2d(const Point2& a, const Point2& b, const Point2& c) {
  int k = a[0] != b[0] ? 0 : 1;
  return (a[k] < c[k] && c[k] < b[k]) || (b[k] < c[k] && c[k] < a[k]);
}

int sign(double x) { return (x > 0) - (x < 0); }

}  // namespace

std::vector<int> polygon_vertices(const std::vector<int>& corners, const MergedPoints& merged,
                                  const PolygonRef& ref) {
  const int n = static_cast<int>(corners.size());
  if (n == 0) refuse(ref, " has no corners");
  const std::size_t num_points = merged.vertex_of_input.size();
  for (int c : corners) {
    if (c < 0 || static_cast<std::size_t>(c) >= num_points)
      refuse(ref, " refers to point " + point_number(c, ref) + "; only " +
                      std::to_string(num_points) + " points exist");
  }
  std::vector<int> sorted(corners);
  std::sort(sorted.begin(), sorted.end());
  auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
  if (repeat != sorted.end()) refuse(ref, ": corner " + point_number(*repeat, ref) + " repeats");

  std::vector<int> vertices(n);
  for (int i = 0; i < n; ++i) vertices[i] = merged.vertex_of_input[corners[i]];
  // Distinct input points that are one vertex: neighbours make a zero-length edge.
  const int edges = n == 2 ? 1 : n;
  for (int i = 0; i < edges && n > 1; ++i) {
    int j = (i + 1) % n;
    if (vertices[i] == vertices[j])
      refuse(ref, ": edge " + point_number(corners[i], ref) + "-" + point_number(corners[j], ref) +
                      " has zero length");
  }
  std::vector<std::pair<int, int>> by_vertex(n);  // (vertex, corner position)
  for (int i = 0; i < n; ++i) by_vertex[i] = {vertices[i], i};
  std::sort(by_vertex.begin(), by_vertex.end());
  for (int k = 1; k < n; ++k) {
    if (by_vertex[k].first == by_vertex[k - 1].first)
      refuse(ref, " touches itself: corners " +
                      point_number(corners[by_vertex[k - 1].second], ref) + " and " +
                      point_number(corners[by_vertex[k].second], ref) + " are the same point");
  }
  return vertices;
}

void check_polygon_area(const std::vector<double>& points, const std::vector<int>& polygon,
                        const PolygonRef& ref) {
  if (polygon.size() < 3) return;
  auto at = [&](int v) { return points.data() + 3 * static_cast<std::size_t>(v); };
  const double* a = at(polygon[0]);
  const double* b = at(polygon[1]);  // corners are distinct, so a != b spans a line
  for (std::size_t i = 2; i < polygon.size(); ++i)
    if (!collinear_3d(a, b, at(polygon[i]))) return;
  refuse(ref, " has zero area");
}

void check_polygon_simple(const std::vector<double>& points, const std::vector<int>& polygon,
                          int axis, const MergedPoints& merged, const PolygonRef& ref) {
  const int n = static_cast<int>(polygon.size());
  if (n < 4) return;  // a triangle with distinct, non-collinear corners is simple
  std::vector<Point2> xy(n);
  for (int i = 0; i < n; ++i) xy[i] = drop_axis(points.data() + 3 * std::size_t(polygon[i]), axis);
  // Boxes in the projection (third coordinate 0), so only projected contacts are candidates.
  std::vector<Box> boxes(n);
  for (int i = 0; i < n; ++i) {
    const Point2 &p = xy[i], &q = xy[(i + 1) % n];
    boxes[i].lo = {std::min(p[0], q[0]), std::min(p[1], q[1]), 0.0};
    boxes[i].hi = {std::max(p[0], q[0]), std::max(p[1], q[1]), 0.0};
  }
  auto name = [&](int corner) { return vertex_number(polygon[corner], merged, ref); };
  auto on_edge = [&](int corner, int edge) {
    refuse(ref, " touches itself: corner " + name(corner) + " lies on edge " + name(edge) + "-" +
                    name((edge + 1) % n));
  };
  // Corner c lies inside edge e (c not an end of e).
  auto inside = [&](int c, int e) {
    const Point2 &a = xy[e], &b = xy[(e + 1) % n];
    return predicates::orient2d(a.data(), b.data(), xy[c].data()) == 0 &&
           strictly_between_2d(a, b, xy[c]);
  };
  auto check_pair = [&](int i, int j) {
    int i1 = (i + 1) % n, j1 = (j + 1) % n;
    if (i1 == j || j1 == i) {    // neighbours: they may only fold back along one line
      int u = i1 == j ? i : i1;  // the ends they do not share
      int w = i1 == j ? j1 : j;
      if (inside(w, i)) on_edge(w, i);
      if (inside(u, j)) on_edge(u, j);
      return;
    }
    for (int c : {j, j1})
      if (inside(c, i)) on_edge(c, i);
    for (int c : {i, i1})
      if (inside(c, j)) on_edge(c, j);
    const Point2 &a = xy[i], &b = xy[i1], &c = xy[j], &d = xy[j1];
    int s1 = sign(predicates::orient2d(a.data(), b.data(), c.data()));
    int s2 = sign(predicates::orient2d(a.data(), b.data(), d.data()));
    int s3 = sign(predicates::orient2d(c.data(), d.data(), a.data()));
    int s4 = sign(predicates::orient2d(c.data(), d.data(), b.data()));
    if (s1 * s2 < 0 && s3 * s4 < 0)
      refuse(ref, " crosses itself: edges " + name(i) + "-" + name(i1) + " and " + name(j) + "-" +
                      name(j1) + " cross");
  };
  // Small polygons (most facets are triangles and quads) take every pair; a tree costs more.
  constexpr int kAllPairsUpTo = 16;
  if (n <= kAllPairsUpTo) {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (boxes[i].overlaps(boxes[j])) check_pair(i, j);
    return;
  }
  BoxTree tree(boxes);
  for (int i = 0; i < n; ++i)
    tree.for_each_overlap(boxes[i], [&](int j) {
      if (j > i) check_pair(i, j);
    });
}

}  // namespace tetmesh::plc
