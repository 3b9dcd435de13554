#include "output/steiner_attributes.h"

#include <algorithm>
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
  return attrs;
}

}  // namespace tetmesh::output
