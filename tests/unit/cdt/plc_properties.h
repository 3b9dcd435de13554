// What every `tetrahedralize("p...", in)` result must satisfy, checked without GoogleTest so the
// PLC fuzz target (tests/fuzz/fuzz_plc.cpp) and the property suite (random_plc_test.cpp) share
// one definition. Each check returns problems as text; an empty list means the mesh passed.
//
// The checks, given the input PLC `in` (facet markers distinct per facet, or at least naming
// the facet's plane) and the output `out`:
//  * the core's exact self-check (check_mesh level 1) and every tet positive (exact orient3d);
//  * the total volume, summed in long double, equals the volume the facets enclose (when known);
//  * every boundary face of the tets is an output face with an input facet's marker;
//  * every output face lies on the plane of a facet with its marker (to a relative 1e-9, as
//    Steiner points are rounded), and the output faces with a marker cover that facet's area
//    (when known) to a relative 1e-12.
// enclosed_volume() and facet_area() derive the expected values from the PLC itself when that
// is unambiguous (one connected closed orientable surface; one polygon per facet).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "check/mesh_check.h"
#include "predicates/predicates.h"
#include "tetmesh/mesh_data.h"

namespace tetmesh::test {

using Vec3 = std::array<long double, 3>;

inline Vec3 vec_at(const std::vector<double>& points, int i) {
  const std::size_t k = 3 * static_cast<std::size_t>(i);
  return {points[k], points[k + 1], points[k + 2]};
}
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline long double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline long double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// Six times the signed volume of tet (a, b, c, d); positive for our (TetGen's) orientation.
inline long double volume6(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(sub(b, a), cross(sub(c, a), sub(d, a)));
}

inline long double mesh_volume(const MeshData& out) {
  long double sum = 0;
  const std::size_t cpt = static_cast<std::size_t>(out.corners_per_tet);
  for (std::size_t t = 0; t < out.num_tets(); ++t) {
    const int* c = &out.tets[cpt * t];
    sum += volume6(vec_at(out.points, c[0]), vec_at(out.points, c[1]), vec_at(out.points, c[2]),
                   vec_at(out.points, c[3]));
  }
  return sum / 6;
}

// Twice the vector area of a polygon (Newell): its length is twice the area of a planar polygon.
inline Vec3 polygon_normal2(const std::vector<double>& points, const std::vector<int>& poly) {
  Vec3 n{0, 0, 0};
  if (poly.size() < 3) return n;
  const Vec3 o = vec_at(points, poly[0]);
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
    const Vec3 c = cross(sub(vec_at(points, poly[i]), o), sub(vec_at(points, poly[i + 1]), o));
    for (int k = 0; k < 3; ++k) n[static_cast<std::size_t>(k)] += c[static_cast<std::size_t>(k)];
  }
  return n;
}

// Coordinates -> one id per distinct point (build_plc merges exact duplicates the same way).
inline std::vector<int> canonical_ids(const std::vector<double>& points) {
  std::map<std::array<double, 3>, int> first;
  std::vector<int> id(points.size() / 3);
  for (std::size_t i = 0; i < id.size(); ++i) {
    const std::array<double, 3> p{points[3 * i], points[3 * i + 1], points[3 * i + 2]};
    id[i] = first.emplace(p, static_cast<int>(i)).first->second;
  }
  return id;
}

inline bool exactly_planar(const std::vector<double>& points, const std::vector<int>& poly) {
  // First non-collinear triple spans the plane; every corner must be on it.
  const double* p = points.data();
  for (std::size_t j = 2; j < poly.size(); ++j) {
    const Vec3 n = cross(sub(vec_at(points, poly[1]), vec_at(points, poly[0])),
                         sub(vec_at(points, poly[j]), vec_at(points, poly[0])));
    if (dot(n, n) == 0) continue;
    for (int v : poly)
      if (predicates::orient3d(p + 3 * poly[0], p + 3 * poly[1], p + 3 * poly[j], p + 3 * v) != 0)
        return false;
    return true;
  }
  return false;
}

// Area of facet f when it is one exactly planar polygon of 3 or more corners (plus any
// isolated points and segments, which add no area), or an outer polygon with hole polygons
// and at least one facet hole point (the largest polygon is taken as the outer one).
inline std::optional<long double> facet_area(const MeshData& in, std::size_t f) {
  std::vector<long double> areas;
  for (const auto& poly : in.facets[f].polygons) {
    if (poly.size() < 3) continue;
    if (!exactly_planar(in.points, poly)) return std::nullopt;
    areas.push_back(norm(polygon_normal2(in.points, poly)) / 2);
  }
  if (areas.empty()) return std::nullopt;
  if (areas.size() == 1) return areas[0];
  if (in.facets[f].holes.empty()) return std::nullopt;
  std::sort(areas.begin(), areas.end());
  long double a = areas.back();
  for (std::size_t i = 0; i + 1 < areas.size(); ++i) a -= areas[i];
  return a;
}

// The volume enclosed by the facets when they form one connected, closed, orientable surface:
// every facet one polygon (isolated points and segments aside), every edge in exactly two
// polygons, no volume holes. Orients the polygons consistently by a walk over shared edges and
// sums the divergence-theorem tets (origin, triangle) of each polygon's fan.
inline std::optional<long double> enclosed_volume(const MeshData& in) {
  if (!in.holes.empty()) return std::nullopt;
  const std::vector<int> id = canonical_ids(in.points);
  std::vector<std::vector<int>> faces;
  for (const auto& facet : in.facets) {
    int big = 0;
    for (const auto& poly : facet.polygons) {
      if (poly.size() < 3) continue;
      if (++big > 1) return std::nullopt;
      std::vector<int> f;
      for (int v : poly) {
        if (v < 0 || static_cast<std::size_t>(v) >= id.size()) return std::nullopt;
        f.push_back(id[static_cast<std::size_t>(v)]);
      }
      if (std::set<int>(f.begin(), f.end()).size() != f.size()) return std::nullopt;
      faces.push_back(f);
    }
  }
  if (faces.empty()) return std::nullopt;
  // Directed edge -> faces using it in that direction.
  std::map<std::pair<int, int>, std::vector<std::pair<int, bool>>> edge_faces;  // (face, forward)
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (std::size_t k = 0; k < faces[i].size(); ++k) {
      const int a = faces[i][k], b = faces[i][(k + 1) % faces[i].size()];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(i), a < b});
    }
  for (const auto& e : edge_faces)
    if (e.second.size() != 2) return std::nullopt;
  std::vector<int> flip(faces.size(), -1);  // 0 keep, 1 reversed
  std::vector<int> stack = {0};
  flip[0] = 0;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const auto& f = faces[static_cast<std::size_t>(i)];
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      for (const auto& [j, forward] : edge_faces[{std::min(a, b), std::max(a, b)}]) {
        if (j == i) continue;
        const bool mine_forward = (a < b) != (flip[static_cast<std::size_t>(i)] == 1);
        // Consistent orientation: the neighbour runs the shared edge the other way.
        const int want = (forward == mine_forward) ? 1 : 0;
        if (flip[static_cast<std::size_t>(j)] < 0) {
          flip[static_cast<std::size_t>(j)] = want;
          stack.push_back(j);
        } else if (flip[static_cast<std::size_t>(j)] != want) {
          return std::nullopt;  // not orientable
        }
      }
    }
  }
  for (int fl : flip)
    if (fl < 0) return std::nullopt;  // more than one component
  long double sum = 0;
  const Vec3 origin = vec_at(in.points, faces[0][0]);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    std::vector<int> f = faces[i];
    if (flip[i]) std::reverse(f.begin(), f.end());
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      sum += volume6(origin, vec_at(in.points, f[0]), vec_at(in.points, f[k]),
                     vec_at(in.points, f[k + 1]));
  }
  return std::fabs(sum) / 6;
}

struct Expected {
  std::optional<long double> volume;
  std::map<int, long double> area_of_marker;  // expected covered area per facet marker
  double volume_tolerance = 1e-10;            // relative
  double area_tolerance = 1e-12;              // relative
  double plane_tolerance = 1e-9;              // relative to the bounding box diagonal
};

// Expected values derived from the PLC: the enclosed volume, and per marker the sum of the
// areas of its facets when each is known (a marker with any unknown facet area is left out).
inline Expected expected_from_plc(const MeshData& in) {
  Expected e;
  e.volume = enclosed_volume(in);
  std::map<int, long double> sum;
  std::set<int> unknown;
  for (std::size_t f = 0; f < in.facets.size(); ++f) {
    const int m = f < in.facet_markers.size() ? in.facet_markers[f] : 0;
    const std::optional<long double> a = facet_area(in, f);
    if (a) sum[m] += *a;
    else unknown.insert(m);
  }
  for (const auto& [m, a] : sum)
    if (!unknown.count(m)) e.area_of_marker[m] = a;
  return e;
}

inline std::string num(long double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17Lg", x);
  return buf;
}

// The checks of the header comment. `check_areas` is off when some facet may lie outside the
// domain (an open or partly removed surface), where its area is legitimately not covered.
inline std::vector<std::string> check_plc_mesh(const MeshData& in, const MeshData& out,
                                               const Expected& e, bool check_areas = true) {
  std::vector<std::string> problems;
  const check::MeshCheckReport r = check::check_mesh(out, 1);
  for (const auto& p : r.problems) problems.push_back("check_mesh: " + p);
  if (!problems.empty()) return problems;
  if (out.corners_per_tet != 4) return {"corners_per_tet is not 4"};
  for (double x : out.points)
    if (!std::isfinite(x)) return {"an output coordinate is not finite"};
  const double* p = out.points.data();
  for (std::size_t t = 0; t < out.num_tets(); ++t) {
    const int* c = &out.tets[4 * t];
    if (!(predicates::orient3d(p + 3 * c[0], p + 3 * c[1], p + 3 * c[2], p + 3 * c[3]) < 0)) {
      problems.push_back("tet " + std::to_string(t) + " is not positive");
      break;
    }
  }
  if (e.volume) {
    const long double v = mesh_volume(out);
    if (std::fabs(v - *e.volume) > e.volume_tolerance * std::max<long double>(*e.volume, 1e-300L))
      problems.push_back("volume " + num(v) + " but the facets enclose " + num(*e.volume));
  }

  // Facet planes per marker (a marker may name several facets).
  std::map<int, std::vector<std::pair<Vec3, Vec3>>> planes;  // marker -> (unit normal, point)
  for (std::size_t f = 0; f < in.facets.size(); ++f) {
    const int m = f < in.facet_markers.size() ? in.facet_markers[f] : 0;
    for (const auto& poly : in.facets[f].polygons) {
      if (poly.size() < 3) continue;
      const Vec3 n = polygon_normal2(in.points, poly);
      const long double len = norm(n);
      if (len == 0) continue;
      planes[m].push_back({{n[0] / len, n[1] / len, n[2] / len}, vec_at(in.points, poly[0])});
    }
  }
  long double diag = 0;
  {
    Vec3 lo{1e300L, 1e300L, 1e300L}, hi{-1e300L, -1e300L, -1e300L};
    for (std::size_t i = 0; i < in.num_points(); ++i)
      for (std::size_t k = 0; k < 3; ++k) {
        lo[k] = std::min<long double>(lo[k], in.points[3 * i + k]);
        hi[k] = std::max<long double>(hi[k], in.points[3 * i + k]);
      }
    diag = in.num_points() ? norm(sub(hi, lo)) : 1;
  }

  std::set<std::array<int, 3>> marked;
  std::map<int, long double> area;
  std::size_t off_plane = 0, bad_marker = 0;
  std::string first_off;
  for (std::size_t i = 0; i < out.num_trifaces(); ++i) {
    std::array<int, 3> v{out.trifaces[3 * i], out.trifaces[3 * i + 1], out.trifaces[3 * i + 2]};
    const int m = i < out.triface_markers.size() ? out.triface_markers[i] : 0;
    const auto it = planes.find(m);
    if (it == planes.end()) {
      ++bad_marker;
      continue;
    }
    bool on_some = false;
    for (const auto& [n, o] : it->second) {
      bool on = true;
      for (int c : v)
        if (std::fabs(dot(n, sub(vec_at(out.points, c), o))) > e.plane_tolerance * diag) on = false;
      on_some = on_some || on;
    }
    if (!on_some && off_plane++ == 0)
      first_off = "face " + std::to_string(i) + " (marker " + std::to_string(m) + ")";
    area[m] += norm(cross(sub(vec_at(out.points, v[1]), vec_at(out.points, v[0])),
                          sub(vec_at(out.points, v[2]), vec_at(out.points, v[0])))) / 2;
    std::sort(v.begin(), v.end());
    marked.insert(v);
  }
  if (bad_marker)
    problems.push_back(std::to_string(bad_marker) + " output faces carry no input facet's marker");
  if (off_plane)
    problems.push_back(std::to_string(off_plane) + " output faces off their facet's plane, first " +
                       first_off);

  // Boundary faces of the tets: each must be an output face on a facet.
  std::map<std::array<int, 3>, int> face_count;
  for (std::size_t t = 0; t < out.num_tets(); ++t) {
    const int* c = &out.tets[4 * t];
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> v{c[(f + 1) % 4], c[(f + 2) % 4], c[(f + 3) % 4]};
      std::sort(v.begin(), v.end());
      ++face_count[v];
    }
  }
  std::size_t unmarked = 0;
  for (const auto& [v, count] : face_count)
    if (count == 1 && !marked.count(v)) ++unmarked;
  if (unmarked)
    problems.push_back(std::to_string(unmarked) + " boundary faces are not on any input facet");

  if (check_areas)
    for (const auto& [m, want] : e.area_of_marker) {
      const long double got = area.count(m) ? area[m] : 0;
      if (std::fabs(got - want) > e.area_tolerance * std::max<long double>(want, 1e-300L))
        problems.push_back("faces with marker " + std::to_string(m) + " cover " + num(got) +
                           " of the facets' area " + num(want));
    }
  return problems;
}

}  // namespace tetmesh::test
