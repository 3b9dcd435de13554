#include "plc_facets.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "context.h"
#include "exact_geometry.h"
#include "plc_coplanar.h"
#include "plc_steiner.h"

namespace tetverify {
namespace {

// Mesh vertex ids sorted by coordinates, for exact lookups of input points.
struct VertexIndex {
  const std::vector<double>& xyz;
  std::vector<int> order;
  // Only the vertices some tet uses (all when there are no tets): with -J the .node keeps
  // unused duplicates of input points, which must not stand for the point.
  VertexIndex(const std::vector<double>& points, const std::vector<int>& tets)
      : xyz(points) {
    std::vector<char> used(points.size() / 3, tets.empty());
    for (int v : tets)
      if (v >= 0 && static_cast<std::size_t>(v) < used.size()) used[v] = 1;
    for (std::size_t v = 0; v < used.size(); ++v)
      if (used[v]) order.push_back(static_cast<int>(v));
    std::sort(order.begin(), order.end(), [&](int a, int b) { return less(at(a), at(b)); });
  }
  const double* at(int v) const { return &xyz[3 * static_cast<std::size_t>(v)]; }
  static bool less(const double* p, const double* q) {
    return std::lexicographical_compare(p, p + 3, q, q + 3);
  }
  int find(const double* p) const {
    auto it = std::lower_bound(order.begin(), order.end(), p,
                               [&](int v, const double* q) { return less(at(v), q); });
    return it != order.end() && std::equal(p, p + 3, at(*it)) ? *it : -1;
  }
};

std::array<double, 6> empty_box() {
  double inf = std::numeric_limits<double>::infinity();
  return {inf, inf, inf, -inf, -inf, -inf};
}

void grow(std::array<double, 6>& box, const double* p) {
  for (int k = 0; k < 3; ++k) {
    box[k] = std::min(box[k], p[k]);
    box[3 + k] = std::max(box[3 + k], p[k]);
  }
}

bool contains(const std::array<double, 6>& outer, const std::array<double, 6>& inner) {
  for (int k = 0; k < 3; ++k)
    if (inner[k] < outer[k] || inner[3 + k] > outer[3 + k]) return false;
  return true;
}

// Facets bucketed by their boxes in a uniform grid over all facet boxes, so that each mesh
// face is tested only against facets whose box overlaps the cell of its first corner
// (a face on a facet lies in the facet's box).
class FacetGrid {
 public:
  explicit FacetGrid(const std::vector<std::array<double, 6>>& boxes) {
    all_ = empty_box();
    for (const auto& b : boxes) {
      if (!(b[0] <= b[3])) continue;  // a facet without points
      grow(all_, b.data());
      grow(all_, b.data() + 3);
    }
    const double cells = std::max<double>(1, static_cast<double>(boxes.size()));
    n_ = std::max(1, std::min(64, static_cast<int>(std::cbrt(cells))));
    cell_.resize(static_cast<std::size_t>(n_) * n_ * n_);
    for (std::size_t f = 0; f < boxes.size(); ++f) {
      if (!(boxes[f][0] <= boxes[f][3])) continue;
      std::array<int, 3> lo = index(boxes[f].data()), hi = index(boxes[f].data() + 3);
      for (int i = lo[0]; i <= hi[0]; ++i)
        for (int j = lo[1]; j <= hi[1]; ++j)
          for (int k = lo[2]; k <= hi[2]; ++k)
            cell_[(static_cast<std::size_t>(i) * n_ + j) * n_ + k].push_back(static_cast<int>(f));
    }
  }
  // Facets whose box may contain p (none when p is outside every box).
  const std::vector<int>& near(const double* p) const {
    for (int k = 0; k < 3; ++k)
      if (!(p[k] >= all_[k] && p[k] <= all_[3 + k])) return none_;
    std::array<int, 3> c = index(p);
    return cell_[(static_cast<std::size_t>(c[0]) * n_ + c[1]) * n_ + c[2]];
  }

 private:
  std::array<int, 3> index(const double* p) const {
    std::array<int, 3> c;
    for (int k = 0; k < 3; ++k) {
      double extent = all_[3 + k] - all_[k];
      double t = extent > 0 ? (p[k] - all_[k]) / extent : 0;
      c[k] = std::clamp(static_cast<int>(t * n_), 0, n_ - 1);
    }
    return c;
  }
  std::array<double, 6> all_;
  int n_ = 1;
  std::vector<std::vector<int>> cell_;
  std::vector<int> none_;
};

// Mesh edges as sorted adjacency lists (CSR).
struct Adjacency {
  std::vector<int> start, next;
  std::vector<int>::const_iterator begin(int v) const { return next.begin() + start[v]; }
  std::vector<int>::const_iterator end(int v) const { return next.begin() + start[v + 1]; }
};

Adjacency mesh_edges(const Context& ctx) {
  // Bucket the 3 other corners of every tet by vertex, then sort and deduplicate each
  // (short) list: much cheaper than sorting all 12 T directed edges together.
  const std::size_t nv = ctx.mesh().num_points(), nt = ctx.mesh().num_tets();
  std::vector<int> start(nv + 1, 0);
  for (std::size_t t = 0; t < nt; ++t)
    for (int i = 0; i < 4; ++i) start[ctx.tet(t)[i] + 1] += 3;
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<int> fill(start.begin(), start.end() - 1), all(start[nv]);
  for (std::size_t t = 0; t < nt; ++t)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        if (i != j) all[fill[ctx.tet(t)[i]]++] = ctx.tet(t)[j];
  Adjacency adj;
  adj.start.assign(nv + 1, 0);
  adj.next.reserve(all.size() / 2);
  for (std::size_t v = 0; v < nv; ++v) {
    auto b = all.begin() + start[v], e = all.begin() + start[v + 1];
    std::sort(b, e);
    adj.next.insert(adj.next.end(), b, std::unique(b, e));
    adj.start[v + 1] = static_cast<int>(adj.next.size());
  }
  return adj;
}

// Walks from mesh vertex a to b along mesh edges whose far end lies strictly between the
// current vertex and b (exactly). In a valid mesh that vertex is unique when it exists.
// Failing that, a Steiner point (with a tolerance: any point) within plc.bound of the line,
// strictly ahead along it, is the next step: the nearest such one along the segment.
void walk(const Context& ctx, const Adjacency& adj, int a, int b, PlcFacets::Segment& s,
          PlcFacets& plc, int segment) {
  std::vector<int> chain{a};
  std::vector<std::pair<int, double>> offsets;
  int v = a;
  const double *pa = ctx.point(a), *pb = ctx.point(b);
  while (v != b && chain.size() <= ctx.mesh().num_points()) {
    int step = -1;
    for (auto it = adj.begin(v); it != adj.end(v) && step < 0; ++it)
      if (*it == b || exact::strictly_between(ctx.point(v), ctx.point(*it), ctx.point(b)))
        step = *it;
    double step_offset = 0, nearest = std::numeric_limits<double>::infinity();
    for (auto it = adj.begin(v); it != adj.end(v) && step < 0 && plc.bound > 0; ++it) {
      double d = 0;
      if (!(plc.steiner[*it] || plc.tolerant) ||
          !exact::segment_step_within(pa, pb, ctx.point(v), ctx.point(*it), plc.bound, &d))
        continue;
      double along = 0;
      for (int k = 0; k < 3; ++k) along += (ctx.point(*it)[k] - pa[k]) * (pb[k] - pa[k]);
      if (along < nearest) nearest = along, step = *it, step_offset = d;
    }
    if (step < 0) {
      s.stuck = v;
      return;
    }
    if (step_offset > 0) offsets.emplace_back(step, step_offset);
    chain.push_back(step);
    v = step;
  }
  if (v != b) return;
  s.chain = std::move(chain);
  for (const auto& [x, d] : offsets)
    if (d > plc.segment_offset.distance) plc.segment_offset = {d, x, segment};
}

double triangle_area(const double* a, const double* b, const double* c) {
  double u[3], v[3];
  for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], v[k] = c[k] - a[k];
  return std::hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                    u[0] * v[1] - u[1] * v[0]) / 2;
}

// Boundary faces on no facet: for each, the facet that holds its other corners (input corners
// exactly or within a tolerance, its centroid not outside the region) with its Steiner corners
// nearest; those farther than the bound are the stray points to name. Diagnosis only.
void find_stray_points(Context& ctx, const FacetGrid& grid, PlcFacets& out) {
  const MeshTopology& topo = ctx.topology();
  std::vector<char> named(out.steiner.size(), 0);
  const double wide = std::numeric_limits<double>::infinity();
  std::size_t examined = 0;
  for (int tf : topo.boundary) {
    if (out.face_facet[tf] != kNoFacet || ++examined > 100000) continue;
    std::array<int, 3> v = outward_face(ctx.mesh(), tf);
    std::vector<int> candidates;
    for (int x : v)
      for (int f : grid.near(ctx.point(x))) candidates.push_back(f);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    int best = -1;
    double best_far = wide;
    std::array<double, 3> best_d{};
    for (int f : candidates) {
      const exact::FacetRegion& region = out.regions[f];
      if (!region.problem().empty()) continue;
      std::array<double, 3> d{};
      bool holds = true;
      double far = 0;
      for (int k = 0; k < 3 && holds; ++k) {
        if (out.steiner[v[k]]) {
          d[k] = region.distance(ctx.point(v[k]));
          far = std::max(far, d[k]);
        } else {
          holds = region.near_plane(ctx.point(v[k]), out.tolerant ? out.bound_of(f) : 0, &d[k]);
        }
      }
      if (!holds || far >= best_far) continue;
      if (region.locate_centroid(ctx.point(v[0]), ctx.point(v[1]), ctx.point(v[2])) < 0) continue;
      best = f, best_far = far, best_d = d;
    }
    if (best < 0) continue;
    for (int k = 0; k < 3; ++k) {
      double within = 0;
      if (!out.steiner[v[k]] || named[v[k]] ||
          out.regions[best].near_plane(ctx.point(v[k]), out.bound_of(best), &within))
        continue;
      named[v[k]] = 1;
      out.stray.push_back({v[k], best, best_d[k]});
    }
  }
}

// The positive tets whose closure contains p (exact orient3d against all four faces).
std::vector<int> locate(const Context& ctx, const double* p) {
  std::vector<int> out;
  for (std::size_t t = 0; t < ctx.mesh().num_tets(); ++t) {
    if (ctx.tet_sign[t] <= 0) continue;
    const int* c = ctx.tet(t);
    const double *a = ctx.point(c[0]), *b = ctx.point(c[1]), *d = ctx.point(c[2]),
                 *e = ctx.point(c[3]);
    if (exact::orient3d(p, b, d, e) >= 0 && exact::orient3d(a, p, d, e) >= 0 &&
        exact::orient3d(a, b, p, e) >= 0 && exact::orient3d(a, b, d, p) >= 0)
      out.push_back(static_cast<int>(t));
  }
  return out;
}

// Whether some positive tet's closure contains the centroid of some triangle of the region.
bool meets_a_tet(const Context& ctx, const exact::FacetRegion& region) {
  const std::vector<double>& xyz = ctx.input()->points;
  for (const std::array<int, 3>& tri : region.region_triangles()) {
    if (tri[0] < 0 || tri[1] < 0 || tri[2] < 0) return true;  // crossing edges: not a valid PLC
    const double *p = &xyz[3 * static_cast<std::size_t>(tri[0])],
                 *q = &xyz[3 * static_cast<std::size_t>(tri[1])],
                 *r = &xyz[3 * static_cast<std::size_t>(tri[2])];
    for (std::size_t t = 0; t < ctx.mesh().num_tets(); ++t) {
      if (ctx.tet_sign[t] <= 0) continue;
      const int* c = ctx.tet(t);
      if (exact::tet_contains_centroid(ctx.point(c[0]), ctx.point(c[1]), ctx.point(c[2]),
                                       ctx.point(c[3]), p, q, r))
        return true;
    }
  }
  return false;
}

}  // namespace

PlcFacets build_plc_facets(Context& ctx) {
  const tetmesh::MeshData& mesh = ctx.mesh();
  const tetmesh::MeshData& input = *ctx.input();
  PlcFacets out;
  VertexIndex index(mesh.points, mesh.tets);
  out.input_vertex.resize(input.num_points());
  for (std::size_t i = 0; i < input.num_points(); ++i)
    out.input_vertex[i] = index.find(&input.points[3 * i]);
  set_steiner_bound(ctx, out);

  const std::size_t nf = input.facets.size();
  out.facet_faces.resize(nf);
  const double planar_tolerance = out.tolerant ? out.bound : 0;
  const double planar_ratio = out.tolerant ? ctx.request().tolerance : 0;
  for (const tetmesh::Facet& f : input.facets) {
    out.regions.emplace_back(input.points, f.polygons, f.holes, planar_tolerance, planar_ratio);
    // 1 + 1e-9: the distance is rounded, the comparisons with the bound are exact.
    const double off = out.regions.back().max_off_plane();
    out.facet_bound.push_back(off > out.bound ? off * (1 + 1e-9) + out.bound : out.bound);
    std::array<double, 6> box = empty_box();
    double perimeter = 0;
    for (const auto& poly : f.polygons)
      for (std::size_t k = 0; k < poly.size(); ++k) {
        const double* p = &input.points[3 * static_cast<std::size_t>(poly[k])];
        grow(box, p);
        const double* q = &input.points[3 * static_cast<std::size_t>(poly[(k + 1) % poly.size()])];
        if (poly.size() > 1) perimeter += std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      }
    out.bbox.push_back(box);
    out.perimeter.push_back(perimeter);
  }
  find_coplanar_groups(ctx, out, ctx.request().merge_coplanar);
  // Rounded Steiner points on a facet's border may stick out of its box by up to the bound.
  // Faces on an exact group may cross between its members: they lie in the group's box.
  std::vector<std::array<double, 6>> reach = out.bbox;
  for (const std::vector<int>& g : out.coplanar_groups)
    for (int f : g) {
      grow(reach[g.front()], out.bbox[f].data());
      grow(reach[g.front()], out.bbox[f].data() + 3);
    }
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      reach[f][k] -= out.bound_of(static_cast<int>(f));
      reach[f][3 + k] += out.bound_of(static_cast<int>(f));
    }

  const FacetGrid grid(reach);
  const MeshTopology& topo = ctx.topology();
  out.face_facet.assign(topo.partner.size(), kNoFacet);
  out.flat_on_facet.assign(mesh.num_tets(), 0);
  out.covered_area.assign(nf, 0);
  out.inexact.assign(nf, 0);
  // Whether vertex x is on facet f's plane: exactly, or within the bound when it may be off:
  // a Steiner point, or with a tolerance any corner of a boundary face. Interior faces keep
  // their input corners exact, and their Steiner corners within the rounding bound (ulps)
  // even with a tolerance: the slivers a mesher leaves between nearly coplanar boundary
  // facets have interior faces within any tolerance of both (ballA.off -p by tetgen: a
  // Steiner point on the segment of a neighbour 0.93 degrees off, 0.00239 from the facet,
  // made a sliver's two upper faces count as on the facet, covering more than its area).
  // Except on a bent facet (PlcFacets::bent): the tets in the folds of the surface cut through
  // its points have interior faces over the facet too, which count as on it unless a flat tet
  // covers them.
  bool boundary_face = false;
  auto on_plane = [&](int f, int x, double* d) {
    double allowed = 0;
    if (out.bent(f) || (out.tolerant && boundary_face))
      allowed = out.bound_of(f);
    else if (out.steiner[x])
      allowed = boundary_face ? out.bound_of(f) : out.rounding_bound;
    return out.regions[f].near_plane(ctx.point(x), allowed, d);
  };
  std::vector<int> candidates;
  for (std::size_t tf = 0; tf < topo.partner.size(); ++tf) {
    int p = topo.partner[tf];
    if (p == kCrowded || (p >= 0 && p < static_cast<int>(tf))) continue;  // once per face
    std::array<int, 3> v = outward_face(mesh, static_cast<int>(tf));
    std::array<double, 6> box = empty_box();
    for (int x : v) grow(box, ctx.point(x));
    boundary_face = p < 0;
    // With a tolerance a face may reach out of its facet's box: the mesher merged facets and
    // flipped an edge between them. Its centroid is still in one of them.
    // A face crossing an edge between members of an exact group may have its first corner in
    // the box of a member that does not hold it: every corner's facets are candidates then.
    candidates.clear();
    for (int k = 0; k < (out.tolerant || !out.coplanar_groups.empty() ? 3 : 1); ++k)
      for (int f : grid.near(ctx.point(v[k]))) candidates.push_back(out.group_front(f));
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    // The first facet holding the face (coplanar facets may overlap); with a tolerance the
    // one whose plane is nearest, as nearly coplanar neighbours hold it too.
    int chosen = kNoFacet;
    std::array<double, 3> chosen_d{};
    double nearest = std::numeric_limits<double>::infinity();
    for (int f : candidates) {
      exact::FacetRegion& region = out.holder(f);
      if ((!out.tolerant && !contains(reach[f], box)) || !region.problem().empty()) continue;
      std::array<double, 3> d{};
      if (!on_plane(f, v[0], &d[0]) || !on_plane(f, v[1], &d[1]) || !on_plane(f, v[2], &d[2]))
        continue;
      int where = region.locate_centroid(ctx.point(v[0]), ctx.point(v[1]), ctx.point(v[2]));
      if (where == 0) out.straddling.push_back({static_cast<int>(tf), f});
      const double far = std::max({d[0], d[1], d[2]});
      if (where <= 0 || (chosen != kNoFacet && !(out.tolerant && far < nearest))) continue;
      chosen = f, chosen_d = d, nearest = far;
    }
    if (chosen == kNoFacet) continue;
    out.face_facet[tf] = chosen;
    if (p >= 0) out.face_facet[p] = chosen;
    out.facet_faces[chosen].push_back(static_cast<int>(tf));
    // The tet on the side the facet's normal points to, when it has all four corners on the
    // facet, is a sliver of rounded points lying flat on it: the facet under it is counted
    // once, by the faces on its upper side (over every stack of slivers exactly one face has
    // no flat tet above it). v is listed outward from tet tf / 4.
    exact::FacetRegion& holder = out.holder(chosen);
    const int facing = holder.facing(ctx.point(v[0]), ctx.point(v[1]), ctx.point(v[2]));
    const int upper = facing < 0 ? static_cast<int>(tf) : (facing > 0 ? p : -1);
    if (upper >= 0) {
      const int apex = ctx.tet(static_cast<std::size_t>(upper / 4))[upper % 4];
      double d = 0;
      // The apex within the same bound as an interior face's corners (on_plane above).
      const double allowed =
          out.bent(chosen) ? out.bound_of(chosen) : (out.steiner[apex] ? out.rounding_bound : 0);
      if (holder.near_plane(ctx.point(apex), allowed, &d)) {
        ++out.faces_over_flat_tets;
        out.flat_on_facet[static_cast<std::size_t>(upper / 4)] = 1;
        continue;
      }
    }
    holder.add_covering(ctx.point(v[0]), ctx.point(v[1]), ctx.point(v[2]));
    out.covered_area[chosen] += triangle_area(ctx.point(v[0]), ctx.point(v[1]), ctx.point(v[2]));
    for (int k = 0; k < 3; ++k) {
      if (out.steiner[v[k]] || chosen_d[k] > 0) out.inexact[chosen] = 1;
      if (chosen_d[k] > out.facet_offset.distance) out.facet_offset = {chosen_d[k], v[k], chosen};
    }
  }
  find_stray_points(ctx, grid, out);

  // The domain from the facets alone, remembering which triangles belong to which facet.
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::size_t> first_triangle(nf + 1, 0);
  for (std::size_t f = 0; f < nf && out.domain.problem.empty(); ++f) {
    if (!out.regions[f].problem().empty())
      out.domain.problem = "facet " + ctx.label(static_cast<long long>(f)) +
                           " is not planar: " + out.regions[f].problem();
    for (const std::array<int, 3>& t : out.regions[f].region_triangles()) {
      if (t[0] < 0 || t[1] < 0 || t[2] < 0)
        out.domain.problem = "facet " + ctx.label(static_cast<long long>(f)) +
                             " has crossing edges";
      triangles.push_back(t);
    }
    first_triangle[f + 1] = triangles.size();
  }
  out.facet_triangles = static_cast<long long>(triangles.size());
  if (out.domain.problem.empty())
    out.domain = exact::plc_domain(input.points, triangles, input.holes);

  out.outside.assign(nf, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    if (!out.regions[f].problem().empty() || !out.facet_faces[out.group_front(f)].empty())
      continue;
    if (out.domain.problem.empty()) {
      bool borders = false;
      for (std::size_t i = first_triangle[f]; i < first_triangle[f + 1]; ++i)
        borders = borders || out.domain.borders_domain[i];
      out.outside[f] = !borders;
    } else {
      out.outside[f] = !meets_a_tet(ctx, out.regions[f]);
    }
  }
  // A group is outside the domain when all its members are.
  for (const std::vector<int>& g : out.coplanar_groups) {
    char all = 1;
    for (int f : g) all = all && out.outside[f];
    for (int f : g) out.outside[f] = all;
  }

  Adjacency adj = mesh_edges(ctx);
  for (std::size_t f = 0; f < nf; ++f)
    for (const auto& poly : input.facets[f].polygons) {
      std::size_t edges = poly.size() == 2 ? 1 : (poly.size() > 2 ? poly.size() : 0);
      for (std::size_t k = 0; k < edges; ++k) {
        PlcFacets::Segment s{static_cast<int>(f), poly[k], poly[(k + 1) % poly.size()], {}, -1};
        int va = out.input_vertex[s.a], vb = out.input_vertex[s.b];
        if (va >= 0 && vb >= 0 && va != vb)
          walk(ctx, adj, va, vb, s, out, static_cast<int>(out.segments.size()));
        s.dropped = is_dropped_edge(ctx, out, s.a, s.b);
        out.segments.push_back(std::move(s));
      }
    }
  find_merged_facets(ctx, out);

  // Regions: flood fill across faces on no facet, and from a tet of volume onto the slivers
  // flat on a facet beside it (both their big faces are on the facet within the bound, so
  // they would be regions of their own). Slivers seed a region only when nothing reaches them.
  const std::size_t nt = mesh.num_tets();
  out.component.assign(nt, -1);
  std::vector<int> stack;
  auto fill = [&](std::size_t seed) {
    out.component[seed] = out.num_components;
    stack.push_back(static_cast<int>(seed));
    while (!stack.empty()) {
      int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 4; ++k) {
        int tf = 4 * t + k, p = topo.partner[tf];
        if (p < 0) continue;
        int u = p / 4;
        if (out.is_constraint(tf) && !out.flat_on_facet[u]) continue;  // into slivers only
        if (out.component[u] >= 0 || ctx.tet_sign[u] <= 0) continue;
        out.component[u] = out.num_components;
        stack.push_back(u);
      }
    }
    ++out.num_components;
  };
  for (int slivers = 0; slivers < 2; ++slivers)
    for (std::size_t seed = 0; seed < nt; ++seed)
      if (out.component[seed] < 0 && ctx.tet_sign[seed] > 0 && out.flat_on_facet[seed] == slivers)
        fill(seed);
  for (std::size_t r = 0; r < input.num_regions(); ++r)
    out.region_tets.push_back(locate(ctx, &input.regions[5 * r]));
  for (std::size_t h = 0; h < input.num_holes(); ++h)
    out.hole_tets.push_back(locate(ctx, &input.holes[3 * h]));
  return out;
}

}  // namespace tetverify
