#include "mesh_cut.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "tet_measures.h"

namespace tetreport {

std::array<int, 2> plane_axes(int axis) {
  if (axis == 0) return {1, 2};
  if (axis == 1) return {0, 2};
  return {0, 1};
}

std::string parse_cut(const std::string& text, CutPlane* plane, bool* has_position) {
  if (text.empty() || (text[0] != 'x' && text[0] != 'y' && text[0] != 'z'))
    return "--cut needs an axis x, y or z, optionally =POSITION (e.g. --cut z=0.5)";
  plane->axis = text[0] - 'x';
  *has_position = false;
  if (text.size() == 1) return "";
  if (text[1] != '=' || text.size() == 2) return "--cut " + text + ": want AXIS or AXIS=POSITION";
  const char* start = text.c_str() + 2;
  char* end = nullptr;
  const double v = std::strtod(start, &end);
  if (end == start || *end != '\0' || !std::isfinite(v))
    return "--cut " + text + ": the position is not a finite number";
  plane->position = v;
  *has_position = true;
  return "";
}

bool used_bounding_box(const tetmesh::MeshData& mesh, double lo[3], double hi[3]) {
  bool any = false;
  for (std::size_t t = 0; t < mesh.num_tets(); ++t) {
    if (!tet_is_usable(mesh, t)) continue;
    for (int k = 0; k < 4; ++k) {
      const double* p =
          &mesh.points[3 * static_cast<std::size_t>(mesh.tets[t * mesh.corners_per_tet + k])];
      for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(p[i])) continue;
        if (!any || p[i] < lo[i]) lo[i] = p[i];
        if (!any || p[i] > hi[i]) hi[i] = p[i];
      }
      any = true;
    }
  }
  return any;
}

CutPlane choose_cut(const double lo[3], const double hi[3], const double* const* tet) {
  bool allowed[3] = {true, true, true};
  if (tet) {
    bool any = false;
    for (int i = 0; i < 3; ++i) {
      double a = tet[0][i], b = tet[0][i];
      for (int k = 1; k < 4; ++k) a = std::min(a, tet[k][i]), b = std::max(b, tet[k][i]);
      allowed[i] = b > a;
      any = any || allowed[i];
    }
    if (!any) allowed[0] = allowed[1] = allowed[2] = true;  // all four corners coincide
  }
  CutPlane plane;
  plane.axis = -1;
  for (int i = 0; i < 3; ++i)
    if (allowed[i] && (plane.axis < 0 || hi[i] - lo[i] < hi[plane.axis] - lo[plane.axis]))
      plane.axis = i;
  plane.position = 0.5 * (lo[plane.axis] + hi[plane.axis]);
  if (tet)
    plane.position =
        0.25 * (tet[0][plane.axis] + tet[1][plane.axis] + tet[2][plane.axis] + tet[3][plane.axis]);
  return plane;
}

std::vector<CutPolygon> cut_mesh(const tetmesh::MeshData& mesh, const CutPlane& plane) {
  std::vector<CutPolygon> out;
  const std::array<int, 2> uv = plane_axes(plane.axis);
  constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (std::size_t t = 0; t < mesh.num_tets(); ++t) {
    if (!tet_is_usable(mesh, t)) continue;
    const double* p[4];
    double d[4];
    int below = 0, above = 0;
    for (int k = 0; k < 4; ++k) {
      p[k] = &mesh.points[3 * static_cast<std::size_t>(mesh.tets[t * mesh.corners_per_tet + k])];
      d[k] = p[k][plane.axis] - plane.position;
      below += d[k] < 0;
      above += d[k] > 0;
    }
    if (below == 0 || above == 0) continue;  // on one side, or only touching the plane
    CutPolygon poly;
    poly.tet = t;
    for (int k = 0; k < 4; ++k)
      if (d[k] == 0) poly.corners.push_back({p[k][uv[0]], p[k][uv[1]]});
    for (const auto& e : kEdges) {
      const double da = d[e[0]], db = d[e[1]];
      if (!((da < 0 && db > 0) || (da > 0 && db < 0))) continue;
      const double s = da / (da - db);
      const double* a = p[e[0]];
      const double* b = p[e[1]];
      poly.corners.push_back(
          {a[uv[0]] + s * (b[uv[0]] - a[uv[0]]), a[uv[1]] + s * (b[uv[1]] - a[uv[1]])});
    }
    if (poly.corners.size() < 3) continue;
    // The section of a tet is convex: order its corners by angle around their mean.
    double cu = 0, cv = 0;
    for (const auto& c : poly.corners) cu += c[0], cv += c[1];
    cu /= poly.corners.size();
    cv /= poly.corners.size();
    std::sort(poly.corners.begin(), poly.corners.end(), [&](const auto& x, const auto& y) {
      return std::atan2(x[1] - cv, x[0] - cu) < std::atan2(y[1] - cv, y[0] - cu);
    });
    out.push_back(std::move(poly));
  }
  return out;
}

}  // namespace tetreport
