#include "output/steiner_attributes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "plc/facet_triangles.h"
#include "plc/projection.h"

namespace tetmesh::output {
namespace {

using cdt::PointKind;
using cdt::VertexId;

double distance(const double* a, const double* b) {
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

// Barycentric weights of p in triangle abc, in the projection that drops `axis`. Outside the
// triangle some weight is negative; the most negative one says how far.
void barycentric(const double* p, const double* a, const double* b, const double* c, int axis,
                 double w[3]) {
  const plc::Point2 P = plc::drop_axis(p, axis), A = plc::drop_axis(a, axis),
                    B = plc::drop_axis(b, axis), C = plc::drop_axis(c, axis);
  auto area = [](const plc::Point2& u, const plc::Point2& v, const plc::Point2& x) {
    return (v[0] - u[0]) * (x[1] - u[1]) - (v[1] - u[1]) * (x[0] - u[0]);
  };
  const double total = area(A, B, C);
  if (total == 0) {
    w[0] = 1, w[1] = w[2] = 0;
    return;
  }
  w[0] = area(P, B, C) / total;
  w[1] = area(A, P, C) / total;
  w[2] = 1.0 - w[0] - w[1];
}

// Barycentric weights of p in tet abcd (doubles); all >= 0 when p is inside.
void barycentric(const double* p, const double* const q[4], double w[4]) {
  auto det = [](const double* a, const double* b, const double* c, const double* d) {
    double u[3], v[3], x[3];
    for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], v[k] = c[k] - a[k], x[k] = d[k] - a[k];
    return u[0] * (v[1] * x[2] - v[2] * x[1]) - u[1] * (v[0] * x[2] - v[2] * x[0]) +
           u[2] * (v[0] * x[1] - v[1] * x[0]);
  };
  const double total = det(q[0], q[1], q[2], q[3]);
  if (total == 0 || !std::isfinite(total)) {
    w[0] = w[1] = w[2] = w[3] = -1;
    return;
  }
  w[0] = det(p, q[1], q[2], q[3]) / total;
  w[1] = det(q[0], p, q[2], q[3]) / total;
  w[2] = det(q[0], q[1], p, q[3]) / total;
  w[3] = 1.0 - w[0] - w[1] - w[2];
}

// An interior point that -Y put where a boundary Steiner point was (InVolume, no -i owner):
// barycentric in a tet of its neighbours, as TetGen interpolates in the tet holding a new point.
// v lies inside its star, so the ray from any link vertex d through v leaves the star through
// a link face F, and v is in the tet (F, d): of the pairs whose corners have attributes
// (`known`) the one holding v deepest (largest smallest weight) is used. False when no pair
// has all corners known yet; with `any`, the deepest pair even if v is outside it, and else
// the neighbours' average.
bool interior_point_attributes(const cdt::CdtMesh& mesh, VertexId v, std::size_t na,
                               const std::vector<char>& known, bool any, std::vector<double>& attrs) {
  std::vector<std::array<VertexId, 3>> faces;
  std::vector<VertexId> link;
  mesh.for_each_tet_around(v, [&](cdt::TetId t) {
    const VertexId* c = mesh.tets().vertices(t);
    std::array<VertexId, 3> f{};
    int n = 0;
    for (int k = 0; k < 4; ++k)
      if (c[k] != v && n < 3) f[static_cast<std::size_t>(n++)] = c[k];
    if (n != 3 || f[0] < 0 || f[1] < 0 || f[2] < 0) return;  // the ghost vertex
    faces.push_back(f);
    link.insert(link.end(), f.begin(), f.end());
  });
  std::sort(link.begin(), link.end());
  link.erase(std::unique(link.begin(), link.end()), link.end());
  auto is_known = [&](VertexId x) { return known[static_cast<std::size_t>(x)] != 0; };
  const double* p = mesh.point(v);
  double best = -std::numeric_limits<double>::infinity(), best_w[4] = {0, 0, 0, 0};
  std::array<VertexId, 4> best_tet{};
  for (const auto& f : faces) {
    if (!is_known(f[0]) || !is_known(f[1]) || !is_known(f[2])) continue;
    for (VertexId d : link) {
      if (d == f[0] || d == f[1] || d == f[2] || !is_known(d)) continue;
      const double* q[4] = {mesh.point(f[0]), mesh.point(f[1]), mesh.point(f[2]), mesh.point(d)};
      double w[4];
      barycentric(p, q, w);
      const double margin = std::min({w[0], w[1], w[2], w[3]});
      if (margin > best) {
        best = margin;
        std::copy(w, w + 4, best_w);
        best_tet = {f[0], f[1], f[2], d};
      }
    }
  }
  double* out = &attrs[na * static_cast<std::size_t>(v)];
  if (best >= -1e-9 || (any && best > -1)) {
    for (std::size_t k = 0; k < na; ++k) {
      double sum = 0;
      for (int c = 0; c < 4; ++c)
        sum += best_w[c] * attrs[na * static_cast<std::size_t>(best_tet[static_cast<std::size_t>(c)]) + k];
      out[k] = sum;
    }
    return true;
  }
  if (!any) return false;
  std::size_t n = 0;
  for (VertexId x : link)
    if (is_known(x)) {
      ++n;
      for (std::size_t k = 0; k < na; ++k) out[k] += attrs[na * static_cast<std::size_t>(x) + k];
    }
  for (std::size_t k = 0; k < na && n > 0; ++k) out[k] /= static_cast<double>(n);
  return true;
}

}  // namespace

std::vector<double> steiner_point_attributes(const plc::Plc& plc, const cdt::CdtMesh& mesh,
                                             const MeshData& in, std::size_t na,
                                             const std::vector<double>& vertex_attributes) {
  const std::size_t ninput = mesh.num_input_points(), nv = mesh.num_points();
  std::vector<double> attrs(vertex_attributes.begin(),
                            vertex_attributes.begin() + static_cast<std::ptrdiff_t>(na * ninput));
  attrs.resize(na * nv, 0.0);
  if (na == 0 || nv == ninput) return attrs;

  // Facet triangles by facet, computed only when some Steiner point lies on a facet.
  std::vector<std::vector<plc::FacetTriangle>> by_facet;
  auto facet_triangles = [&](int facet) -> const std::vector<plc::FacetTriangle>& {
    if (by_facet.empty()) {
      by_facet.resize(plc.facets.size());
      for (const plc::FacetTriangle& t : plc::facet_triangles(plc))
        by_facet[static_cast<std::size_t>(t.facet)].push_back(t);
    }
    return by_facet[static_cast<std::size_t>(facet)];
  };
  const bool added_columns = in.num_add_point_attributes == static_cast<int>(na) &&
                             in.add_point_attributes.size() * 3 >= na * in.add_points.size();

  for (std::size_t v = ninput; v < nv; ++v) {
    const VertexId id = static_cast<VertexId>(v);
    const double* p = mesh.point(id);
    double* out = &attrs[na * v];
    const int owner = mesh.owner(id);
    if (mesh.kind(id) == PointKind::OnSegment) {
      const plc::Segment& s = plc.segments[static_cast<std::size_t>(owner)];
      const double* a = plc.point(s.a);
      const double length = distance(a, plc.point(s.b));
      const double t = length > 0 ? std::clamp(distance(a, p) / length, 0.0, 1.0) : 0.0;
      for (std::size_t k = 0; k < na; ++k)
        out[k] = (1 - t) * attrs[na * static_cast<std::size_t>(s.a) + k] +
                 t * attrs[na * static_cast<std::size_t>(s.b) + k];
    } else if (mesh.kind(id) == PointKind::OnFacet) {
      // The facet triangle that holds p (the least negative weight when rounding puts p just
      // outside every one).
      const plc::FacetTriangle* best = nullptr;
      double best_w[3] = {1, 0, 0}, best_margin = -std::numeric_limits<double>::infinity();
      for (const plc::FacetTriangle& t : facet_triangles(owner)) {
        const double *a = plc.point(t.v[0]), *b = plc.point(t.v[1]), *c = plc.point(t.v[2]);
        const int axis = plc::projection_axis(a, b, c);
        if (axis < 0) continue;
        double w[3];
        barycentric(p, a, b, c, axis, w);
        const double margin = std::min({w[0], w[1], w[2]});
        if (margin > best_margin) {
          best_margin = margin;
          best = &t;
          std::copy(w, w + 3, best_w);
        }
        if (margin >= 0) break;
      }
      if (best)
        for (std::size_t k = 0; k < na; ++k) {
          double sum = 0;
          for (int c = 0; c < 3; ++c)
            sum += best_w[c] * attrs[na * static_cast<std::size_t>(best->v[c]) + k];
          out[k] = sum;
        }
    } else if (mesh.kind(id) == PointKind::InVolume && owner >= 0 && added_columns) {
      std::copy(in.add_point_attributes.begin() + static_cast<std::ptrdiff_t>(na * owner),
                in.add_point_attributes.begin() + static_cast<std::ptrdiff_t>(na * (owner + 1)),
                out);
    }
  }

  // -Y's interior points last: their neighbours may be Steiner points of any kind, or other
  // interior points (in passes, each using the ones done before).
  std::vector<char> known(nv, 1);
  std::vector<VertexId> interior;
  for (std::size_t v = ninput; v < nv; ++v) {
    const VertexId id = static_cast<VertexId>(v);
    if (mesh.kind(id) == PointKind::Removed ||
        (mesh.kind(id) == PointKind::InVolume && mesh.owner(id) < 0)) {
      known[v] = 0;
      if (mesh.kind(id) == PointKind::InVolume && mesh.tet_of_vertex(id) >= 0) interior.push_back(id);
    }
  }
  for (bool any = false; !interior.empty();) {
    std::vector<VertexId> left;
    for (VertexId v : interior) {
      if (interior_point_attributes(mesh, v, na, known, any, attrs))
        known[static_cast<std::size_t>(v)] = 1;
      else
        left.push_back(v);
    }
    any = left.size() == interior.size();  // no progress: take the best there is
    interior = left;
  }
  return attrs;
}

}  // namespace tetmesh::output
