// triangulate_2d in three phases: the Delaunay triangulation of every vertex
// (triangulate_2d_delaunay), the constraint edges one by one (triangulate_2d_constraints),
// then the flood fill that keeps the bounded region (triangulate_2d_regions).
#include "plc/triangulate_2d.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "delaunay/spatial_sort.h"
#include "predicates/predicates.h"
#include "plc/triangulate_2d_constraints.h"
#include "plc/triangulate_2d_delaunay.h"
#include "plc/triangulate_2d_mesh.h"
#include "plc/triangulate_2d_regions.h"
#include "tetmesh/error.h"

namespace tetmesh::plc {
namespace {

[[noreturn]] void throw_input(const std::string& what) { throw Error(ErrorKind::Input, what); }

void check_graph(const Graph2d& graph) {
  if (graph.xy.size() % 2 != 0)
    throw_input(std::to_string(graph.xy.size()) + " coordinates do not make whole 2D points");
  if (graph.edges.size() % 2 != 0)
    throw_input(std::to_string(graph.edges.size()) + " edge ends do not make whole edges");
  if (graph.holes.size() % 2 != 0)
    throw_input(std::to_string(graph.holes.size()) + " hole coordinates do not make whole points");
  for (std::size_t i = 0; i < graph.xy.size(); ++i)
    if (!std::isfinite(graph.xy[i]))
      throw_input("vertex " + std::to_string(i / 2) + " has a non-finite coordinate");
  for (std::size_t i = 0; i < graph.holes.size(); ++i)
    if (!std::isfinite(graph.holes[i]))
      throw_input("hole " + std::to_string(i / 2) + " has a non-finite coordinate");
  const std::size_t n = graph.xy.size() / 2;
  for (std::size_t e = 0; 2 * e < graph.edges.size(); ++e) {
    const int a = graph.edges[2 * e], b = graph.edges[2 * e + 1];
    for (const int v : {a, b})
      if (v < 0 || static_cast<std::size_t>(v) >= n)
        throw_input("constraint edge " + std::to_string(e) + " refers to vertex " +
                    std::to_string(v) + "; only " + std::to_string(n) + " vertices exist");
    if (a == b)
      throw_input("constraint edge " + std::to_string(e) + " joins vertex " + std::to_string(a) +
                  " to itself");
  }
}

// BRIO + Hilbert order of the vertices (the 3D sort on z = 0).
std::vector<std::uint32_t> insertion_order(const std::vector<double>& xy) {
  const std::size_t n = xy.size() / 2;
  std::vector<double> xyz(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    xyz[3 * i] = xy[2 * i];
    xyz[3 * i + 1] = xy[2 * i + 1];
  }
  return delaunay::brio_order(xyz.data(), n);
}

// A lone triangle bounded by its three edges (most facets of surface files, and every facet
// of them until recovery puts Steiner points on it): its own triangulation, no mesh built.
// Empty when the graph is anything else.
std::vector<int> lone_triangle(const Graph2d& graph) {
  if (graph.xy.size() != 6 || graph.edges.size() != 6 || !graph.holes.empty()) return {};
  int seen[3] = {0, 0, 0};
  for (std::size_t e = 0; e < 6; e += 2) {
    const int a = graph.edges[e], b = graph.edges[e + 1];
    seen[3 - a - b] += 1;  // the edge {a, b} of a triangle misses vertex 3 - a - b
  }
  if (seen[0] != 1 || seen[1] != 1 || seen[2] != 1) return {};
  const double* p = graph.xy.data();
  const double o = predicates::orient2d(p, p + 2, p + 4);
  if (o == 0) return {};
  return o > 0 ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 2, 1};
}

}  // namespace

std::vector<int> triangulate_2d(const Graph2d& graph) {
  check_graph(graph);
  std::vector<int> lone = lone_triangle(graph);
  if (!lone.empty()) return lone;
  const int n = static_cast<int>(graph.xy.size() / 2);
  cdt2d::TriMesh2d mesh(graph.xy.data(), n);
  if (!cdt2d::build_delaunay_2d(mesh, insertion_order(graph.xy))) return {};

  cdt2d::ConstraintInserter constraints(mesh, graph.edges);
  for (std::size_t e = 0; 2 * e < graph.edges.size(); ++e) constraints.insert(static_cast<int>(e));

  const std::vector<bool> keep = cdt2d::facet_triangles(mesh, graph.holes);
  std::vector<int> triangles;
  for (int t = 0; t < mesh.num_slots(); ++t)
    if (keep[t])
      for (int k = 0; k < 3; ++k) triangles.push_back(mesh.vertex(t, k));
  return triangles;
}

}  // namespace tetmesh::plc
