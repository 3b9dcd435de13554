// Generated PLCs (as MeshData, through the public API) for random_plc_test.cpp. Each family
// builds an input whose enclosed volume, facet areas and regions are known by construction, so
// the test can compare the mesh with numbers that do not come from the mesher.
//
// Every facet gets its own marker (100 + its index) unless the family says otherwise, so the
// output faces of a facet can be told apart. Randomness comes from a fixed-seed SplitMix64, the
// same on every platform.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "plc_properties.h"
#include "unit_sphere_octahedron.h"
#include "tetmesh/mesh_data.h"

namespace tetmesh::test {

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * (next() >> 11) * 0x1.0p-53; }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }

 private:
  std::uint64_t state_;
};

// A PLC under construction: points merged by exact coordinates, facets with their own marker.
class PlcBuilder {
 public:
  int point(double x, double y, double z) {
    const std::array<double, 3> p{x, y, z};
    auto it = ids_.find(p);
    if (it != ids_.end()) return it->second;
    const int id = static_cast<int>(m_.points.size() / 3);
    m_.points.insert(m_.points.end(), {x, y, z});
    ids_.emplace(p, id);
    return id;
  }
  // Adds a facet; returns its marker. `area` (when >= 0) is the area it must be covered by.
  int facet(std::vector<std::vector<int>> polygons, long double area = -1,
            std::vector<double> holes = {}) {
    Facet f;
    f.polygons = std::move(polygons);
    f.holes = std::move(holes);
    const int marker = 100 + static_cast<int>(m_.facets.size());
    m_.facets.push_back(std::move(f));
    m_.facet_markers.push_back(marker);
    if (area >= 0) expected_.area_of_marker[marker] = area;
    return marker;
  }
  void hole(double x, double y, double z) { m_.holes.insert(m_.holes.end(), {x, y, z}); }
  void region(double x, double y, double z, double attribute) {
    m_.regions.insert(m_.regions.end(), {x, y, z, attribute, -1.0});
  }
  MeshData& mesh() { return m_; }
  Expected& expected() { return expected_; }

 private:
  MeshData m_;
  Expected expected_;
  std::map<std::array<double, 3>, int> ids_;
};

struct PlcCase {
  std::string name;
  MeshData in;
  Expected expected;
  // Voxel families: the label of the cell holding a point (0 outside), to check regions.
  std::vector<double> xs, ys, zs;  // cell boundaries
  std::vector<int> labels;         // nx * ny * nz, x fastest; 0 empty, -1 hole
  // Isolated points and segments (coordinates) that must appear in the mesh.
  std::vector<std::array<double, 3>> isolated;
  std::vector<std::array<double, 6>> segments;
};

// Cells of a grid with boundaries xs, ys, zs, each labelled (0 empty, > 0 a region label, -1 a
// hole cell with a hole point at its centre). Every unit face between cells of different labels
// is a quad facet; with `region_points`, a region point at each labelled cell's centre carries
// attribute 10 * label. Expected volume: the labelled cells.
inline PlcCase voxel_case(const std::string& name, const std::vector<double>& xs,
                          const std::vector<double>& ys, const std::vector<double>& zs,
                          const std::vector<int>& labels, bool region_points) {
  const int nx = static_cast<int>(xs.size()) - 1, ny = static_cast<int>(ys.size()) - 1,
            nz = static_cast<int>(zs.size()) - 1;
  auto label = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) return 0;
    return labels[static_cast<std::size_t>(i + nx * (j + ny * k))];
  };
  const std::vector<double>* axes[3] = {&xs, &ys, &zs};
  PlcBuilder b;
  long double volume = 0;
  for (int k = -1; k < nz; ++k)
    for (int j = -1; j < ny; ++j)
      for (int i = -1; i < nx; ++i) {
        const int here = label(i, j, k);
        if (here > 0)
          volume += (xs[static_cast<std::size_t>(i) + 1] - xs[static_cast<std::size_t>(i)]) *
                    static_cast<long double>(ys[static_cast<std::size_t>(j) + 1] - ys[static_cast<std::size_t>(j)]) *
                    (zs[static_cast<std::size_t>(k) + 1] - zs[static_cast<std::size_t>(k)]);
        const int cell[3] = {i, j, k};
        for (int axis = 0; axis < 3; ++axis) {
          int n[3] = {i, j, k};
          ++n[axis];
          const int there = label(n[0], n[1], n[2]);
          if (here == there) continue;
          if (n[axis] < 0 || cell[(axis + 1) % 3] < 0 || cell[(axis + 2) % 3] < 0) continue;
          const int count[3] = {nx, ny, nz};
          if (n[axis] > count[axis] || cell[(axis + 1) % 3] >= count[(axis + 1) % 3] ||
              cell[(axis + 2) % 3] >= count[(axis + 2) % 3])
            continue;
          // The face at axis coordinate n[axis], spanning the other two axes' cell.
          const int u = (axis + 1) % 3, v = (axis + 2) % 3;
          const double c0 = (*axes[axis])[static_cast<std::size_t>(n[axis])];
          const double u0 = (*axes[u])[static_cast<std::size_t>(cell[u])],
                       u1 = (*axes[u])[static_cast<std::size_t>(cell[u]) + 1];
          const double v0 = (*axes[v])[static_cast<std::size_t>(cell[v])],
                       v1 = (*axes[v])[static_cast<std::size_t>(cell[v]) + 1];
          std::vector<int> quad;
          for (const auto& [a, c] : {std::pair{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}}) {
            double p[3];
            p[axis] = c0;
            p[u] = a;
            p[v] = c;
            quad.push_back(b.point(p[0], p[1], p[2]));
          }
          // A face between a hole cell and the outside is not in the domain.
          const bool hole_outside = (here == -1 && there == 0) || (here == 0 && there == -1);
          b.facet({quad}, hole_outside ? -1 : static_cast<long double>(u1 - u0) * (v1 - v0));
        }
      }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int l = label(i, j, k);
        const double cx = (xs[static_cast<std::size_t>(i)] + xs[static_cast<std::size_t>(i) + 1]) / 2,
                     cy = (ys[static_cast<std::size_t>(j)] + ys[static_cast<std::size_t>(j) + 1]) / 2,
                     cz = (zs[static_cast<std::size_t>(k)] + zs[static_cast<std::size_t>(k) + 1]) / 2;
        if (l == -1) b.hole(cx, cy, cz);
        if (l > 0 && region_points) b.region(cx, cy, cz, 10.0 * l);
      }
  PlcCase c;
  c.name = name;
  c.in = b.mesh();
  c.expected = b.expected();
  c.expected.volume = volume;
  c.xs = xs;
  c.ys = ys;
  c.zs = zs;
  c.labels = labels;
  return c;
}

// An axis-aligned box's six faces as facets (outward order irrelevant for the mesher).
inline void box_facets(PlcBuilder& b, const double lo[3], const double hi[3]) {
  int v[8];
  for (int i = 0; i < 8; ++i)
    v[i] = b.point(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]);
  const double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
  b.facet({{v[0], v[2], v[3], v[1]}}, static_cast<long double>(dx) * dy);
  b.facet({{v[4], v[5], v[7], v[6]}}, static_cast<long double>(dx) * dy);
  b.facet({{v[0], v[1], v[5], v[4]}}, static_cast<long double>(dx) * dz);
  b.facet({{v[2], v[6], v[7], v[3]}}, static_cast<long double>(dx) * dz);
  b.facet({{v[0], v[4], v[6], v[2]}}, static_cast<long double>(dy) * dz);
  b.facet({{v[1], v[3], v[7], v[5]}}, static_cast<long double>(dy) * dz);
}

// A box with a box-shaped volume hole inside (hole point at its centre).
inline PlcCase box_with_box_hole(Random& r, int n) {
  const double lo[3] = {0, 0, 0};
  const double hi[3] = {r.uniform(2, 5), r.uniform(2, 5), r.uniform(2, 5)};
  double ilo[3], ihi[3];
  long double inner = 1;
  for (int k = 0; k < 3; ++k) {
    ilo[k] = r.uniform(0.2, 0.45) * hi[k];
    ihi[k] = r.uniform(0.55, 0.8) * hi[k];
    inner *= ihi[k] - ilo[k];
  }
  PlcBuilder b;
  box_facets(b, lo, hi);
  box_facets(b, ilo, ihi);
  b.hole((ilo[0] + ihi[0]) / 2, (ilo[1] + ihi[1]) / 2, (ilo[2] + ihi[2]) / 2);
  PlcCase c;
  c.name = "box with box hole " + std::to_string(n);
  c.in = b.mesh();
  c.expected = b.expected();
  c.expected.volume = static_cast<long double>(hi[0]) * hi[1] * hi[2] - inner;
  return c;
}

// Integer box [0,a]x[0,b]x[0,c] whose faces carry every integer grid point as an isolated point
// (1-corner polygons): all points cospherical/cocircular in many ways.
inline PlcCase integer_box_with_grid_points(int a, int bb, int cc) {
  PlcBuilder b;
  const double lo[3] = {0, 0, 0};
  const double hi[3] = {double(a), double(bb), double(cc)};
  box_facets(b, lo, hi);
  PlcCase c;
  const int size[3] = {a, bb, cc};
  for (int f = 0; f < 6; ++f) {
    const int axis = f < 2 ? 2 : (f < 4 ? 1 : 0);  // box_facets order: z, z, y, y, x, x
    const double at = (f % 2) ? hi[axis] : 0;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int i = 1; i < size[u]; ++i)
      for (int j = 1; j < size[v]; ++j) {
        double p[3];
        p[axis] = at;
        p[u] = i;
        p[v] = j;
        b.mesh().facets[static_cast<std::size_t>(f)].polygons.push_back({b.point(p[0], p[1], p[2])});
        c.isolated.push_back({p[0], p[1], p[2]});
      }
  }
  c.name = "integer box " + std::to_string(a) + "x" + std::to_string(bb) + "x" + std::to_string(cc) +
           " with grid points";
  c.in = b.mesh();
  c.expected = b.expected();
  c.expected.volume = static_cast<long double>(a) * bb * cc;
  return c;
}

// A thin slab [0,L]x[0,W]x[0,t] with random isolated points on its two large faces.
inline PlcCase thin_slab(Random& r, double t, int points) {
  PlcBuilder b;
  const double lo[3] = {0, 0, 0};
  const double hi[3] = {r.uniform(1, 3), r.uniform(1, 3), t};
  box_facets(b, lo, hi);
  PlcCase c;
  for (int i = 0; i < points; ++i) {
    const int f = i % 2;
    const double p[3] = {r.uniform(0.05, 0.95) * hi[0], r.uniform(0.05, 0.95) * hi[1], f ? t : 0.0};
    b.mesh().facets[static_cast<std::size_t>(f)].polygons.push_back({b.point(p[0], p[1], p[2])});
    c.isolated.push_back({p[0], p[1], p[2]});
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "thin slab t=%g with %d points", t, points);
  c.name = buf;
  c.in = b.mesh();
  c.expected = b.expected();
  c.expected.volume = static_cast<long double>(hi[0]) * hi[1] * t;
  return c;
}

// Star-shaped polyhedron: an octahedron subdivided `levels` times, vertices on the unit sphere
// moved to radii in [1 - bump, 1 + bump]. Volume and areas from the facets themselves.
inline PlcCase star_polyhedron(Random& r, int levels, double bump, int n) {
  const cdt::test::SphereMesh sphere = cdt::test::unit_sphere_octahedron(levels);
  const auto& pts = sphere.points;
  const auto& tris = sphere.triangles;
  PlcBuilder b;
  for (auto& p : pts) {
    const double radius = r.uniform(1 - bump, 1 + bump);
    b.point(p[0] * radius, p[1] * radius, p[2] * radius);
  }
  for (const auto& t : tris) b.facet({{t[0], t[1], t[2]}});
  PlcCase c;
  char buf[80];
  std::snprintf(buf, sizeof buf, "star polyhedron %d: %d levels, bump %.2f", n, levels, bump);
  c.name = buf;
  c.in = b.mesh();
  c.expected = expected_from_plc(c.in);
  return c;
}

// n-gon prism, top turned by `twist` degrees, each side quad cut along the diagonal from bottom
// corner i to top corner i+1 (reflex for positive twists: Schönhardt's polyhedron for n = 3).
inline PlcCase twisted_prism(int n, double twist) {
  const double pi = std::acos(-1.0);
  PlcBuilder b;
  std::vector<int> bottom, top;
  for (int level = 0; level < 2; ++level)
    for (int i = 0; i < n; ++i) {
      const double angle = 2 * pi * i / n + (level ? twist * pi / 180 : 0);
      (level ? top : bottom).push_back(b.point(std::cos(angle), std::sin(angle), level ? 1.5 : 0.0));
    }
  b.facet({bottom});
  b.facet({top});
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    b.facet({{bottom[static_cast<std::size_t>(i)], bottom[static_cast<std::size_t>(j)], top[static_cast<std::size_t>(j)]}});
    b.facet({{bottom[static_cast<std::size_t>(i)], top[static_cast<std::size_t>(j)], top[static_cast<std::size_t>(i)]}});
  }
  PlcCase c;
  char buf[64];
  std::snprintf(buf, sizeof buf, "twisted %d-prism %+.1f deg", n, twist);
  c.name = buf;
  c.in = b.mesh();
  c.expected = expected_from_plc(c.in);
  return c;
}

// A 2D polygon in (x, z), extruded along y from 0 to depth: front, back and one quad per edge.
inline PlcCase extruded(const std::string& name, const std::vector<std::array<double, 2>>& profile,
                        double depth) {
  PlcBuilder b;
  std::vector<int> front, back;
  long double area2 = 0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const auto& p = profile[i];
    const auto& q = profile[(i + 1) % profile.size()];
    area2 += static_cast<long double>(p[0]) * q[1] - static_cast<long double>(q[0]) * p[1];
    front.push_back(b.point(p[0], 0, p[1]));
    back.push_back(b.point(p[0], depth, p[1]));
  }
  const long double area = std::fabs(area2) / 2;
  b.facet({front}, area);
  b.facet({back}, area);
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const std::size_t j = (i + 1) % profile.size();
    const long double len = std::hypot(static_cast<long double>(profile[j][0]) - profile[i][0],
                                       static_cast<long double>(profile[j][1]) - profile[i][1]);
    b.facet({{front[i], front[j], back[j], back[i]}}, len * depth);
  }
  PlcCase c;
  c.name = name;
  c.in = b.mesh();
  c.expected = b.expected();
  c.expected.volume = area * depth;
  return c;
}

// A box whose top face has `slots` thin slots (width w, depth d) cut into it.
inline PlcCase comb(int slots, double w, double d) {
  const double pitch = 1.0 / slots, width = 1.0, height = 1.0;
  std::vector<std::array<double, 2>> profile = {{0, 0}, {width, 0}, {width, height}};
  for (int s = slots - 1; s >= 0; --s) {
    const double x = s * pitch + (pitch - w) / 2;
    profile.push_back({x + w, height});
    profile.push_back({x + w, height - d});
    profile.push_back({x, height - d});
    profile.push_back({x, height});
  }
  profile.push_back({0, height});
  char buf[64];
  std::snprintf(buf, sizeof buf, "comb %d slots w=%g d=%g", slots, w, d);
  return extruded(buf, profile, 0.5);
}

// A fan of `wedges` thin wedges around the y axis, each `degrees` wide, sharing their radial
// faces (internal facets at small dihedral angles). Region label w + 1 for wedge w.
inline PlcCase wedge_fan(int wedges, double degrees, double length) {
  const double pi = std::acos(-1.0);
  const double depth = 0.7;
  PlcBuilder b;
  const int o0 = b.point(0, 0, 0), o1 = b.point(0, depth, 0);
  std::vector<int> f, k;
  std::vector<std::array<double, 2>> rim;
  for (int j = 0; j <= wedges; ++j) {
    const double a = j * degrees * pi / 180;
    rim.push_back({length * std::cos(a), length * std::sin(a)});
    f.push_back(b.point(rim.back()[0], 0, rim.back()[1]));
    k.push_back(b.point(rim.back()[0], depth, rim.back()[1]));
  }
  long double volume = 0;
  for (int j = 0; j <= wedges; ++j)
    b.facet({{o0, f[static_cast<std::size_t>(j)], k[static_cast<std::size_t>(j)], o1}},
            static_cast<long double>(length) * depth);
  for (int j = 0; j < wedges; ++j) {
    const std::size_t a = static_cast<std::size_t>(j), c = a + 1;
    const long double tri =
        std::fabs(static_cast<long double>(rim[a][0]) * rim[c][1] -
                  static_cast<long double>(rim[c][0]) * rim[a][1]) / 2;
    const long double chord = std::hypot(static_cast<long double>(rim[c][0]) - rim[a][0],
                                         static_cast<long double>(rim[c][1]) - rim[a][1]);
    b.facet({{o0, f[a], f[c]}}, tri);
    b.facet({{o1, k[a], k[c]}}, tri);
    b.facet({{f[a], f[c], k[c], k[a]}}, chord * depth);
    volume += tri * depth;
    const double mid = (j + 0.5) * degrees * pi / 180;
    b.region(0.6 * length * std::cos(mid), depth / 2, 0.6 * length * std::sin(mid), j + 1);
  }
  PlcCase c;
  char buf[64];
  std::snprintf(buf, sizeof buf, "wedge fan %d x %g deg", wedges, degrees);
  c.name = buf;
  c.in = b.mesh();
  c.expected = b.expected();
  c.expected.volume = volume;
  return c;
}

// A box [0,X]x[0,Y]x[0,Z] with a square tunnel along z: top and bottom are facets with a hole
// polygon and a facet hole point in it; four walls line the tunnel (genus 1).
inline PlcCase tunnel_box(Random& r, int n) {
  const double X = r.uniform(2, 4), Y = r.uniform(2, 4), Z = r.uniform(0.5, 2);
  const double x0 = r.uniform(0.3, 0.45) * X, x1 = r.uniform(0.55, 0.7) * X;
  const double y0 = r.uniform(0.3, 0.45) * Y, y1 = r.uniform(0.55, 0.7) * Y;
  PlcBuilder b;
  int out[2][4], in[2][4];
  for (int l = 0; l < 2; ++l) {
    const double z = l ? Z : 0;
    out[l][0] = b.point(0, 0, z);
    out[l][1] = b.point(X, 0, z);
    out[l][2] = b.point(X, Y, z);
    out[l][3] = b.point(0, Y, z);
    in[l][0] = b.point(x0, y0, z);
    in[l][1] = b.point(x1, y0, z);
    in[l][2] = b.point(x1, y1, z);
    in[l][3] = b.point(x0, y1, z);
  }
  const long double cap = static_cast<long double>(X) * Y - static_cast<long double>(x1 - x0) * (y1 - y0);
  for (int l = 0; l < 2; ++l)
    b.facet({{out[l][0], out[l][1], out[l][2], out[l][3]}, {in[l][0], in[l][1], in[l][2], in[l][3]}}, cap,
            {(x0 + x1) / 2, (y0 + y1) / 2, l ? Z : 0});
  const double wall_out[4] = {X, Y, X, Y}, wall_in[4] = {x1 - x0, y1 - y0, x1 - x0, y1 - y0};
  for (int s = 0; s < 4; ++s) {
    const int t = (s + 1) % 4;
    b.facet({{out[0][s], out[0][t], out[1][t], out[1][s]}}, static_cast<long double>(wall_out[s]) * Z);
    b.facet({{in[0][s], in[0][t], in[1][t], in[1][s]}}, static_cast<long double>(wall_in[s]) * Z);
  }
  PlcCase c;
  c.name = "tunnel box " + std::to_string(n) + " (facets with hole polygons)";
  c.in = b.mesh();
  c.expected = b.expected();
  c.expected.volume = cap * Z;
  return c;
}

// Two boxes stacked in z; the shared face is an internal facet with a square hole polygon and a
// facet hole point, so the two boxes are one region. Region label 1 everywhere.
inline PlcCase stacked_boxes_with_holed_internal_facet(Random& r) {
  const double X = r.uniform(1, 3), Y = r.uniform(1, 3), Z = r.uniform(0.5, 2);
  const double lo[3] = {0, 0, 0}, hi[3] = {X, Y, 2 * Z};
  PlcBuilder b;
  box_facets(b, lo, hi);
  // Side faces of the tall box get a point at height Z in their edges: make them two facets
  // each instead, so the internal facet's edges are edges of the side facets.
  MeshData& m = b.mesh();
  m.facets.resize(2);
  m.facet_markers.resize(2);
  b.expected().area_of_marker.erase(102);
  b.expected().area_of_marker.erase(103);
  b.expected().area_of_marker.erase(104);
  b.expected().area_of_marker.erase(105);
  const int c0 = b.point(0, 0, Z), c1 = b.point(X, 0, Z), c2 = b.point(X, Y, Z), c3 = b.point(0, Y, Z);
  const int corners[4] = {c0, c1, c2, c3};
  const double len[4] = {X, Y, X, Y};
  const double cx[4] = {0, X, X, 0}, cy[4] = {0, 0, Y, Y};
  for (int s = 0; s < 4; ++s) {
    const int t = (s + 1) % 4;
    for (int l = 0; l < 2; ++l) {
      const double za = l * Z, zb = (l + 1) * Z;
      b.facet({{b.point(cx[s], cy[s], za), b.point(cx[t], cy[t], za), b.point(cx[t], cy[t], zb),
                b.point(cx[s], cy[s], zb)}},
              static_cast<long double>(len[s]) * Z);
    }
  }
  const double x0 = 0.3 * X, x1 = 0.6 * X, y0 = 0.4 * Y, y1 = 0.7 * Y;
  b.facet({{corners[0], corners[1], corners[2], corners[3]},
           {b.point(x0, y0, Z), b.point(x1, y0, Z), b.point(x1, y1, Z), b.point(x0, y1, Z)}},
          static_cast<long double>(X) * Y - static_cast<long double>(x1 - x0) * (y1 - y0),
          {(x0 + x1) / 2, (y0 + y1) / 2, Z});
  PlcCase c;
  c.name = "stacked boxes, internal facet with a hole";
  c.in = b.mesh();
  c.expected = b.expected();
  c.expected.volume = static_cast<long double>(X) * Y * 2 * Z;
  c.xs = {0, X};
  c.ys = {0, Y};
  c.zs = {0, 2 * Z};
  c.labels = {1};
  return c;
}

// A box whose faces carry random isolated points and random segments strictly inside them.
inline PlcCase box_with_points_and_segments(Random& r, int n) {
  const double lo[3] = {0, 0, 0};
  const double hi[3] = {r.uniform(1, 3), r.uniform(1, 3), r.uniform(1, 3)};
  PlcBuilder b;
  box_facets(b, lo, hi);
  PlcCase c;
  auto on_face = [&](int f) {
    const int axis = f < 2 ? 2 : (f < 4 ? 1 : 0);
    std::array<double, 3> p;
    for (int k = 0; k < 3; ++k) p[static_cast<std::size_t>(k)] = r.uniform(0.1, 0.9) * hi[k];
    p[static_cast<std::size_t>(axis)] = (f % 2) ? hi[axis] : 0;
    return p;
  };
  // At most one segment per face, so segments never cross; points off them almost surely.
  for (int f = 0; f < 6; ++f) {
    const int what = r.below(4);  // 0 nothing, 1 point, 2 segment, 3 both
    auto& polys = b.mesh().facets[static_cast<std::size_t>(f)].polygons;
    if (what & 1) {
      const std::array<double, 3> p = on_face(f);
      polys.push_back({b.point(p[0], p[1], p[2])});
      c.isolated.push_back(p);
    }
    if (what & 2) {
      const std::array<double, 3> p = on_face(f), q = on_face(f);
      polys.push_back({b.point(p[0], p[1], p[2]), b.point(q[0], q[1], q[2])});
      c.segments.push_back({p[0], p[1], p[2], q[0], q[1], q[2]});
    }
  }
  c.name = "box with isolated points and segments " + std::to_string(n);
  c.in = b.mesh();
  c.expected = b.expected();
  c.expected.volume = static_cast<long double>(hi[0]) * hi[1] * hi[2];
  return c;
}

}  // namespace tetmesh::test
