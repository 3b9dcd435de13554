// Hand-built PLCs for the CDT tests, made without build_plc so these tests exercise recovery
// alone: vertices as given (distinct), segments = polygon edges, each facet's plane and axis.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "plc/plc.h"
#include "plc/projection.h"
#include "unit_sphere_octahedron.h"

namespace tetmesh::cdt::test {

inline plc::Plc make_plc(const std::vector<double>& points,
                         const std::vector<std::vector<int>>& polygons,
                         const std::vector<int>& markers = {}) {
  plc::Plc p;
  p.points = points;
  const int n = static_cast<int>(points.size() / 3);
  for (int i = 0; i < n; ++i) {
    p.vertex_of_input.push_back(i);
    p.input_of_vertex.push_back(i);
  }
  std::map<std::pair<int, int>, std::vector<int>> segs;
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    plc::PlcFacet facet;
    facet.polygons = {polygons[f]};
    facet.marker = markers.empty() ? 0 : markers[f];
    facet.input_facet = static_cast<int>(f);
    const auto& poly = polygons[f];
    for (std::size_t i = 0; i < poly.size(); ++i) {
      int a = poly[i], b = poly[(i + 1) % poly.size()];
      if (a > b) std::swap(a, b);
      segs[{a, b}].push_back(static_cast<int>(f));
    }
    // First non-collinear triple.
    bool found = false;
    for (std::size_t i = 1; i + 1 < poly.size() && !found; ++i) {
      const int axis = plc::projection_axis(p.point(poly[0]), p.point(poly[i]), p.point(poly[i + 1]));
      if (axis < 0) continue;
      facet.plane = {poly[0], poly[i], poly[i + 1]};
      facet.drop_axis = axis;
      found = true;
    }
    p.facets.push_back(facet);
  }
  for (auto& s : segs) {
    plc::Segment seg;
    seg.a = s.first.first;
    seg.b = s.first.second;
    seg.facets = s.second;
    p.segments.push_back(seg);
  }
  return p;
}

// Unit cube [0,1]^3 scaled by `size`, six quads.
inline plc::Plc cube(double size = 1.0) {
  std::vector<double> pts;
  for (int i = 0; i < 8; ++i) {
    pts.push_back((i & 1) * size);
    pts.push_back((i >> 1 & 1) * size);
    pts.push_back((i >> 2 & 1) * size);
  }
  return make_plc(pts, {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4},
                        {1, 3, 7, 5}},
                  {1, 2, 3, 4, 5, 6});
}

// Schönhardt's twisted triangular prism: the side quads are cut along their reflex diagonals,
// so no tetrahedralization of its six vertices alone exists; a Steiner point is needed.
inline plc::Plc schoenhardt(double twist_degrees = 30) {
  std::vector<double> pts;
  const double pi = std::acos(-1.0);
  for (int level = 0; level < 2; ++level)
    for (int i = 0; i < 3; ++i) {
      const double angle = 2 * pi * i / 3 + (level ? twist_degrees * pi / 180 : 0);
      pts.push_back(std::cos(angle));
      pts.push_back(std::sin(angle));
      pts.push_back(level ? 1.0 : 0.0);
    }
  std::vector<std::vector<int>> faces = {{0, 2, 1}, {3, 4, 5}};
  for (int i = 0; i < 3; ++i) {
    const int a = i, b = (i + 1) % 3, c = 3 + i, d = 3 + (i + 1) % 3;
    // Diagonal a-d: with the top turned counterclockwise this edge is reflex.
    faces.push_back({a, b, d});
    faces.push_back({a, d, c});
  }
  return make_plc(pts, faces);
}

}  // namespace tetmesh::cdt::test

namespace tetmesh::cdt::test {

// A star-shaped, non-convex closed surface: an octahedron subdivided `levels` times, each vertex
// pushed to a pseudo-random radius in [1 - bump, 1 + bump]. Radial pushing keeps it free of
// self-intersections; its triangles are mostly not Delaunay, so recovery has work to do.
inline plc::Plc bumpy_sphere(int levels, double bump, unsigned seed) {
  const SphereMesh sphere = unit_sphere_octahedron(levels);
  std::vector<double> pts;
  for (const auto& p : sphere.points) pts.insert(pts.end(), p.begin(), p.end());
  const std::vector<std::array<int, 3>>& tris = sphere.triangles;
  unsigned state = seed * 2654435761u + 1;
  for (std::size_t v = 0; v < pts.size() / 3; ++v) {
    state = state * 1664525u + 1013904223u;
    const double r = 1 - bump + 2 * bump * (state >> 8) / double(1u << 24);
    for (int c = 0; c < 3; ++c) pts[3 * v + c] *= r;
  }
  std::vector<std::vector<int>> polys;
  for (const auto& t : tris) polys.push_back({t[0], t[1], t[2]});
  return make_plc(pts, polys);
}

}  // namespace tetmesh::cdt::test
