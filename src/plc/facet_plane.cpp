#include "plc/facet_plane.h"

#include <algorithm>
#include <cmath>

#include "plc/projection.h"
#include "predicates/predicates.h"

namespace tetmesh::plc {
namespace {

const double* at(const std::vector<double>& points, int v) {
  return points.data() + 3 * static_cast<std::size_t>(v);
}

double distance(const double* p, const double* q) {
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                   (p[2] - q[2]) * (p[2] - q[2]));
}

}  // namespace

std::vector<int> facet_vertices(const std::vector<std::vector<int>>& polygons) {
  std::vector<int> vertices;
  for (const auto& polygon : polygons) vertices.insert(vertices.end(), polygon.begin(), polygon.end());
  if (vertices.empty()) return vertices;
  std::sort(vertices.begin() + 1, vertices.end());
  vertices.erase(std::unique(vertices.begin() + 1, vertices.end()), vertices.end());
  vertices.erase(std::remove(vertices.begin() + 1, vertices.end(), vertices[0]), vertices.end());
  return vertices;
}

double flatness_ratio(const double* a, const double* b, const double* c, const double* d) {
  const double volume6 = predicates::orient3d(a, b, c, d);
  if (volume6 == 0) return 0;
  const double l = (distance(a, b) + distance(b, c) + distance(c, a) + distance(a, d) +
                    distance(b, d) + distance(c, d)) /
                   6;
  return std::fabs(volume6) / 6 / (l * l * l);
}

bool find_facet_plane(const std::vector<double>& points, const std::vector<int>& vertices,
                      FacetPlane& plane) {
  if (vertices.size() < 3) return false;
  const int a = vertices[0];
  const double* pa = at(points, a);
  int b = vertices[1];
  for (int v : vertices)
    if (distance(pa, at(points, v)) > distance(pa, at(points, b))) b = v;
  const double* pb = at(points, b);
  int c = -1;
  double best = -1;
  for (int v : vertices) {
    const double* p = at(points, v);
    double u[3], w[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = pb[k] - pa[k];
      w[k] = p[k] - pa[k];
    }
    double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    double area = std::fabs(n[0]) + std::fabs(n[1]) + std::fabs(n[2]);
    if (area > best) best = area, c = v;
  }
  // c stays -1 when every area is NaN (coordinate differences past the double range).
  int axis = c >= 0 ? projection_axis(pa, pb, at(points, c)) : -1;
  for (std::size_t i = 0; axis < 0 && i < vertices.size(); ++i) {
    c = vertices[i];
    axis = projection_axis(pa, pb, at(points, c));
  }
  if (axis < 0) return false;
  plane.plane = {a, b, c};
  plane.drop_axis = axis;
  return true;
}

Flatness facet_flatness(const std::vector<double>& points, const std::vector<int>& vertices,
                        const FacetPlane& plane) {
  Flatness flat;
  const double* p[3] = {at(points, plane.plane[0]), at(points, plane.plane[1]),
                        at(points, plane.plane[2])};
  for (int v : vertices) {
    const double* d = at(points, v);
    if (predicates::orient3d(p[0], p[1], p[2], d) == 0) continue;
    flat.exact = false;
    const double ratio = flatness_ratio(p[0], p[1], p[2], d);
    if (flat.worst_vertex < 0 || ratio > flat.worst_ratio) {
      flat.worst_vertex = v;
      flat.worst_ratio = ratio;
    }
  }
  return flat;
}

}  // namespace tetmesh::plc
