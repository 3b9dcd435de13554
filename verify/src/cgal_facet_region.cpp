// FacetRegion on CGAL: a 2D constrained Delaunay triangulation over
// Exact_predicates_exact_constructions_kernel (centroids and areas are rational), flood-filled
// from the outside and from the hole points across unconstrained edges.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include "exact_geometry.h"
#include "facet_region.h"
#include "plc/facet_plane.h"

namespace tetverify::exact {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = K::FT;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<char, K>;  // 1: inside the region
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_intersections_tag>;
using Point2 = K::Point_2;
// Areas are summed in the kernel's exact type directly: lazy numbers would evaluate through
// std::call_once per node (12% of a 944k-tet run in CGAL's locking alone).
using Exact = FT::ET;

// b: the point farthest from a; c: the point making the largest triangle with a and b (in
// doubles: a choice only, every test against the plane stays exact). Near-collinear first
// points would tilt the plane of a facet that is planar only within a tolerance.
void choose_large_triangle(const std::vector<double>& xyz, const std::vector<int>& ids, int a,
                           int& b, int& c) {
  auto at = [&](int i) { return &xyz[3 * static_cast<std::size_t>(i)]; };
  auto sub = [](const double* p, const double* q) {
    return std::array<double, 3>{p[0] - q[0], p[1] - q[1], p[2] - q[2]};
  };
  double far = -1, large = -1;
  for (int i : ids) {
    auto d = sub(at(i), at(a));
    double len = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (len > far) far = len, b = i;
  }
  auto u = sub(at(b), at(a));
  for (int i : ids) {
    auto v = sub(at(i), at(a));
    double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
           z = u[0] * v[1] - u[1] * v[0];
    double area = x * x + y * y + z * z;
    if (area > large && !collinear(at(a), at(b), at(i))) large = area, c = i;
  }
}

}  // namespace

struct FacetRegion::Impl {
  std::string problem;
  std::array<double, 9> plane{};  // three non-collinear facet points
  int axis = 2;                   // the dropped coordinate
  double area_scale = 1;          // true area / projected area, rounded (messages only)
  Cdt cdt;
  Exact covered = 0;
  mutable Exact region_twice_area = -1;  // computed on first use
  double max_off_plane = 0;

  Point2 project(const double* p) const {
    return Point2(p[(axis + 1) % 3], p[(axis + 2) % 3]);
  }
  static Exact twice_area(const Exact (&a)[2], const Exact (&b)[2], const Exact (&c)[2]) {
    Exact d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    return d < 0 ? Exact(-d) : d;
  }
  void exact_projection(const double* p, Exact (&out)[2]) const {
    out[0] = Exact(p[(axis + 1) % 3]);
    out[1] = Exact(p[(axis + 2) % 3]);
  }
};

FacetRegion::FacetRegion(const std::vector<double>& xyz,
                         const std::vector<std::vector<int>>& polygons,
                         const std::vector<double>& holes, double planar_tolerance,
                         double planar_ratio, const InsideTest* inside)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  auto at = [&](int i) { return &xyz[3 * static_cast<std::size_t>(i)]; };
  // The plane: the first point, the first point different from it, and the first point not
  // collinear with both (exact).
  std::vector<int> ids;
  for (const auto& poly : polygons) ids.insert(ids.end(), poly.begin(), poly.end());
  int a = ids.empty() ? -1 : ids[0], b = -1, c = -1;
  for (int i : ids)
    if (b < 0 && !std::equal(at(i), at(i) + 3, at(a))) b = i;
  for (int i : ids)
    if (b >= 0 && c < 0 && !collinear(at(a), at(b), at(i))) c = i;
  if (c < 0) {
    m.problem = "all its points are collinear";
    return;
  }
  if (planar_tolerance > 0) choose_large_triangle(xyz, ids, a, b, c);
  for (int k = 0; k < 3; ++k) {
    m.plane[k] = at(a)[k];
    m.plane[3 + k] = at(b)[k];
    m.plane[6 + k] = at(c)[k];
  }
  // The -T rule is tetmesh's own (plc/facet_plane.h: its triangle of points, its v / l^3 of
  // each point with it, the same function build_plc calls), so a facet tetmesh -T accepts is
  // accepted here with the same T. A rounded measure compared with the user's number: it
  // decides which input facets count as planar, never anything about the mesh.
  bool flat_enough = false;
  if (planar_ratio > 0) {
    const std::vector<int> vertices = tetmesh::plc::facet_vertices(polygons);
    tetmesh::plc::FacetPlane rule_plane;
    flat_enough = tetmesh::plc::find_facet_plane(xyz, vertices, rule_plane) &&
                  tetmesh::plc::facet_flatness(xyz, vertices, rule_plane).worst_ratio <= planar_ratio;
  }
  for (int i : ids) {
    double d = 0;
    if (!near_plane(at(i), planar_tolerance, &d) && !flat_enough) {
      m.problem = "point " + std::to_string(i) + " is not on the plane of the others" +
                  (planar_tolerance > 0 ? " (within the tolerance)" : "");
      return;
    }
    m.max_off_plane = std::max(m.max_off_plane, d);
  }
  // Normal n = (b - a) x (c - a), exactly; project along its largest component.
  FT u[3], v[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = FT(at(b)[k]) - FT(at(a)[k]);
    v[k] = FT(at(c)[k]) - FT(at(a)[k]);
  }
  FT n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  FT best = CGAL::abs(n[0]);
  m.axis = 0;
  for (int k = 1; k < 3; ++k)
    if (CGAL::abs(n[k]) > best) {
      best = CGAL::abs(n[k]);
      m.axis = k;
    }
  double len = std::sqrt(CGAL::to_double(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]));
  m.area_scale = len / CGAL::to_double(best);

  auto insert = [&](int i) {
    Cdt::Vertex_handle vh = m.cdt.insert(m.project(at(i)));
    vh->info() = i;
    return vh;
  };
  for (const auto& poly : polygons) {
    if (poly.size() == 1) insert(poly[0]);
    std::size_t edges = poly.size() == 2 ? 1 : (poly.size() > 2 ? poly.size() : 0);
    for (std::size_t k = 0; k < edges; ++k) {
      int p = poly[k], q = poly[(k + 1) % poly.size()];
      if (std::equal(at(p), at(p) + 3, at(q))) continue;
      Cdt::Vertex_handle vp = insert(p), vq = insert(q);
      m.cdt.insert_constraint(vp, vq);
    }
  }
  for (auto vit = m.cdt.finite_vertices_begin(); vit != m.cdt.finite_vertices_end(); ++vit)
    if (vit->info() < -1 || vit->info() >= static_cast<int>(xyz.size() / 3)) vit->info() = -1;

  if (inside) {
    for (auto f = m.cdt.all_faces_begin(); f != m.cdt.all_faces_end(); ++f) {
      std::array<int, 3> ids{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
      bool known = !m.cdt.is_infinite(f) && ids[0] >= 0 && ids[1] >= 0 && ids[2] >= 0;
      f->info() = known && (*inside)(ids) ? 1 : 0;
    }
    return;
  }
  // Flood fill the outside from the infinite faces and the hole points.
  std::deque<Cdt::Face_handle> todo;
  for (auto f = m.cdt.all_faces_begin(); f != m.cdt.all_faces_end(); ++f) {
    f->info() = 1;
    if (m.cdt.is_infinite(f)) todo.push_back(f);
  }
  for (std::size_t h = 0; h + 2 < holes.size(); h += 3) {
    Cdt::Locate_type lt;
    int li;
    Cdt::Face_handle f = m.cdt.locate(m.project(&holes[h]), lt, li);
    if (f != Cdt::Face_handle() && lt != Cdt::OUTSIDE_AFFINE_HULL) todo.push_back(f);
  }
  while (!todo.empty()) {
    Cdt::Face_handle f = todo.front();
    todo.pop_front();
    if (!f->info()) continue;
    f->info() = 0;
    for (int i = 0; i < 3; ++i)
      if (!f->is_constrained(i) && f->neighbor(i)->info()) todo.push_back(f->neighbor(i));
  }
}

FacetRegion::~FacetRegion() = default;
FacetRegion::FacetRegion(FacetRegion&&) noexcept = default;

const std::string& FacetRegion::problem() const { return impl_->problem; }

bool FacetRegion::on_plane(const double* p) const {
  const double* q = impl_->plane.data();
  return orient3d(q, q + 3, q + 6, p) == 0;
}

bool FacetRegion::near_plane(const double* p, double bound, double* distance) const {
  *distance = 0;
  if (on_plane(p)) return true;
  const double* q = impl_->plane.data();
  bool near = plane_distance_at_most(q, q + 3, q + 6, p, bound > 0 ? bound : 0, distance);
  return bound > 0 && near;
}

double FacetRegion::max_off_plane() const { return impl_->max_off_plane; }

double FacetRegion::distance(const double* p) const {
  double d = 0;
  near_plane(p, 0, &d);
  return d;
}

int FacetRegion::locate_centroid(const double* a, const double* b, const double* c) const {
  const Impl& m = *impl_;
  if (!m.problem.empty() || m.cdt.dimension() < 2) return -1;
  Point2 pa = m.project(a), pb = m.project(b), pc = m.project(c);
  Point2 centre((pa.x() + pb.x() + pc.x()) / 3, (pa.y() + pb.y() + pc.y()) / 3);
  Cdt::Locate_type lt;
  int li;
  Cdt::Face_handle f = m.cdt.locate(centre, lt, li);
  switch (lt) {
    case Cdt::VERTEX:
      return 0;
    case Cdt::EDGE:
      if (f->is_constrained(li)) return 0;
      return f->info() && !m.cdt.is_infinite(f) ? 1 : -1;
    case Cdt::FACE:
      return f->info() ? 1 : -1;
    default:
      return -1;
  }
}

int FacetRegion::axis() const { return impl_->axis; }

int FacetRegion::polygon_orientation(const std::vector<double>& xyz,
                                     const std::vector<int>& polygon) const {
  const Impl& m = *impl_;
  // Twice the signed area: the sum of the cross products of consecutive corners (shoelace),
  // in exact rationals.
  Exact twice = 0;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    Exact p[2], q[2];
    m.exact_projection(&xyz[3 * static_cast<std::size_t>(polygon[k])], p);
    m.exact_projection(&xyz[3 * static_cast<std::size_t>(polygon[(k + 1) % polygon.size()])], q);
    twice += p[0] * q[1] - p[1] * q[0];
  }
  return twice > 0 ? 1 : (twice < 0 ? -1 : 0);
}

int FacetRegion::facing(const double* a, const double* b, const double* c) const {
  const Impl& m = *impl_;
  const double* q = m.plane.data();
  auto turn = [&](const double* x, const double* y, const double* z) {
    CGAL::Orientation o = CGAL::orientation(m.project(x), m.project(y), m.project(z));
    return o == CGAL::LEFT_TURN ? 1 : (o == CGAL::RIGHT_TURN ? -1 : 0);
  };
  return turn(a, b, c) * turn(q, q + 3, q + 6);
}

void FacetRegion::add_covering(const double* a, const double* b, const double* c) {
  Impl& m = *impl_;
  Exact pa[2], pb[2], pc[2];
  m.exact_projection(a, pa);
  m.exact_projection(b, pb);
  m.exact_projection(c, pc);
  m.covered += Impl::twice_area(pa, pb, pc);
}

int FacetRegion::compare_area(double* covered, double* region) const {
  const Impl& m = *impl_;
  if (m.region_twice_area < 0) {
    Exact sum = 0;
    for (auto f = m.cdt.finite_faces_begin(); f != m.cdt.finite_faces_end(); ++f) {
      if (!f->info()) continue;
      Exact p[3][2];
      for (int k = 0; k < 3; ++k) {
        p[k][0] = CGAL::exact(f->vertex(k)->point().x());
        p[k][1] = CGAL::exact(f->vertex(k)->point().y());
      }
      sum += Impl::twice_area(p[0], p[1], p[2]);
    }
    m.region_twice_area = sum;
  }
  const Exact& total = m.region_twice_area;
  *covered = CGAL::to_double(m.covered) / 2 * m.area_scale;
  *region = CGAL::to_double(total) / 2 * m.area_scale;
  return m.covered < total ? -1 : (total < m.covered ? 1 : 0);
}

double FacetRegion::area_difference() const {
  double covered = 0, region = 0;
  compare_area(&covered, &region);
  const Impl& m = *impl_;
  return CGAL::to_double(m.covered - m.region_twice_area) / 2 * m.area_scale;
}

std::vector<std::array<int, 3>> FacetRegion::region_triangles() const {
  std::vector<std::array<int, 3>> out;
  for (auto f = impl_->cdt.finite_faces_begin(); f != impl_->cdt.finite_faces_end(); ++f)
    if (f->info())
      out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return out;
}

}  // namespace tetverify::exact
