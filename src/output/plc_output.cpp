#include "output/plc_output.h"

#include <algorithm>
#include <cstddef>
#include <set>
#include <utility>

#include "output/edges.h"
#include "output/faces.h"
#include "output/second_order.h"
#include "output/steiner_attributes.h"

namespace tetmesh::output {
namespace {

using cdt::FaceHandle;
using cdt::kNoSubface;
using cdt::TetId;
using cdt::VertexId;
using delaunay::face_handle;
using delaunay::tet_of;

}  // namespace

MeshData build_plc_output(const Options& options, const MeshData& in, const plc::Plc& plc,
                          const cdt::CdtMesh& mesh, const cdt::Recovery& recovery,
                          const cdt::Domain& domain) {
  const delaunay::TetMesh& tm = mesh.tets();
  const std::size_t slots = tm.num_slots();
  const std::size_t nv = mesh.num_points();
  const std::size_t ninput = mesh.num_input_points();

  // Kept tets in slot order, and which vertices they use.
  std::vector<int> tet_index(slots, -1);
  std::vector<char> used(nv, 0);
  int kept = 0;
  for (std::size_t t = 0; t < slots; ++t) {
    if (domain.region[t] < 0) continue;
    tet_index[t] = kept++;
    for (int c = 0; c < 4; ++c) used[static_cast<std::size_t>(tm.vertices(static_cast<TetId>(t))[c])] = 1;
  }

  MeshData out;
  out.first_number = options.zero_index ? 0 : in.first_number;
  // Output points: the used vertices (all input points, duplicates too, with -J), then the
  // used Steiner points. new_id: mesh vertex -> output point; from_input: output point ->
  // input point, or -1 for a Steiner point.
  std::vector<int> new_id(nv, -1);
  std::vector<int> from_input;
  if (options.jettison) {
    for (std::size_t v = 0; v < ninput; ++v)
      if (used[v]) {
        new_id[v] = static_cast<int>(from_input.size());
        from_input.push_back(plc.input_of_vertex[v]);
      }
  } else {
    for (std::size_t i = 0; i < in.num_points(); ++i) {
      const std::size_t v = static_cast<std::size_t>(plc.vertex_of_input[i]);
      if (plc.input_of_vertex[v] == static_cast<int>(i)) new_id[v] = static_cast<int>(i);
      from_input.push_back(static_cast<int>(i));
    }
  }
  for (std::size_t v = ninput; v < nv; ++v)
    if (used[v]) {
      new_id[v] = static_cast<int>(from_input.size());
      from_input.push_back(-1);
    }
  const int next = static_cast<int>(from_input.size());
  const std::size_t na = static_cast<std::size_t>(in.num_point_attributes);
  const bool attributes = na > 0 && in.point_attributes.size() >= na * in.num_points();
  out.num_point_attributes = attributes ? in.num_point_attributes : 0;
  out.points.resize(3 * static_cast<std::size_t>(next));
  for (std::size_t v = 0; v < nv; ++v)
    if (new_id[v] >= 0)
      std::copy(mesh.point(static_cast<VertexId>(v)), mesh.point(static_cast<VertexId>(v)) + 3,
                out.points.begin() + 3 * new_id[v]);
  for (std::size_t o = 0; o < from_input.size(); ++o)
    if (from_input[o] >= 0)  // duplicates have no vertex of their own: their input coordinates
      std::copy(in.points.begin() + 3 * from_input[o], in.points.begin() + 3 * from_input[o] + 3,
                out.points.begin() + 3 * static_cast<std::ptrdiff_t>(o));
  if (attributes) {
    out.point_attributes.assign(na * static_cast<std::size_t>(next), 0.0);
    for (std::size_t o = 0; o < from_input.size(); ++o)
      if (from_input[o] >= 0)
        std::copy(in.point_attributes.begin() + static_cast<std::ptrdiff_t>(na) * from_input[o],
                  in.point_attributes.begin() + static_cast<std::ptrdiff_t>(na) * (from_input[o] + 1),
                  out.point_attributes.begin() + static_cast<std::ptrdiff_t>(na * o));
    if (nv > ninput) {
      std::vector<double> vertex_attributes(na * ninput);
      for (std::size_t v = 0; v < ninput; ++v)
        std::copy_n(in.point_attributes.begin() +
                        static_cast<std::ptrdiff_t>(na * static_cast<std::size_t>(plc.input_of_vertex[v])),
                    na, vertex_attributes.begin() + static_cast<std::ptrdiff_t>(na * v));
      const std::vector<double> all = steiner_point_attributes(plc, mesh, in, na, vertex_attributes);
      for (std::size_t v = ninput; v < nv; ++v)
        if (new_id[v] >= 0)
          std::copy_n(all.begin() + static_cast<std::ptrdiff_t>(na * v), na,
                      out.point_attributes.begin() + static_cast<std::ptrdiff_t>(na) * new_id[v]);
    }
  }

  const int region_columns = options.region_attributes > 0 ? 1 : 0;
  out.num_tet_attributes = region_columns;
  out.tets.reserve(4 * static_cast<std::size_t>(kept));
  std::vector<int> neighbors;
  neighbors.reserve(4 * static_cast<std::size_t>(kept));
  for (std::size_t t = 0; t < slots; ++t) {
    if (tet_index[t] < 0) continue;
    const VertexId* c = tm.vertices(static_cast<TetId>(t));
    for (int k = 0; k < 4; ++k) out.tets.push_back(new_id[static_cast<std::size_t>(c[k])]);
    for (int f = 0; f < 4; ++f)
      neighbors.push_back(tet_index[static_cast<std::size_t>(tet_of(tm.neighbor(static_cast<TetId>(t), f)))]);
    if (region_columns)
      out.tet_attributes.push_back(domain.attribute[static_cast<std::size_t>(domain.region[t])]);
  }

  // Faces: marked ones from their lower-numbered kept tet; with -f every face so.
  const bool have_markers = !in.facet_markers.empty();
  const auto& subfaces = recovery.subfaces();
  std::vector<int> point_marker(static_cast<std::size_t>(next), 0);
  std::vector<char> on_boundary(static_cast<std::size_t>(next), 0);
  for (std::size_t t = 0; t < slots; ++t) {
    const int me = tet_index[t];
    if (me < 0) continue;
    const VertexId* c = tm.vertices(static_cast<TetId>(t));
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = face_handle(static_cast<TetId>(t), f);
      const int other = neighbors[4 * static_cast<std::size_t>(me) + static_cast<std::size_t>(f)];
      if (other >= 0 && other < me) continue;  // listed from the other tet
      const int sub = mesh.face_mark(h);
      if (sub == kNoSubface && !(options.all_faces || other < 0)) continue;
      int marker = 0;
      if (sub != kNoSubface) {
        const int facet = subfaces[static_cast<std::size_t>(sub)].facet;
        marker = facet >= 0 ? plc.facets[static_cast<std::size_t>(facet)].marker : 0;
        if (!have_markers && other < 0) marker = 1;
      } else if (other < 0) {
        marker = 1;  // cannot happen once recovery is complete: the boundary is all marked
      }
      for (int k = 0; k < 3; ++k) {
        const int v = new_id[static_cast<std::size_t>(c[kFaceCorners[f][k]])];
        out.trifaces.push_back(v);
        if (other < 0) on_boundary[static_cast<std::size_t>(v)] = 1;
        if (sub != kNoSubface && marker != 0 && point_marker[static_cast<std::size_t>(v)] == 0)
          point_marker[static_cast<std::size_t>(v)] = marker;
      }
      out.triface_markers.push_back(marker);
    }
  }
  // Point markers (manual 4.1.1): input marker, else a facet's, else 1 on the boundary.
  const bool input_markers = in.point_markers.size() == in.num_points();
  for (std::size_t o = 0; o < from_input.size(); ++o) {
    int& m = point_marker[o];
    if (input_markers && from_input[o] >= 0) {
      const int given = in.point_markers[static_cast<std::size_t>(from_input[o])];
      if (given != 0) m = given;
    }
    if (m == 0 && on_boundary[o]) m = 1;
  }
  out.point_markers = std::move(point_marker);

  EdgeTable edge_table;
  std::vector<int> edge_markers;
  if (options.edges || options.order == 2) {
    edge_table = collect_edges(out.tets, out.num_points());
    // As tetgen -pe: 1 on the subsegments (the PLC's segments as chains of edges), else 0.
    std::set<std::pair<int, int>> subsegments;
    for (const auto& chain : recovery.segment_chains())
      for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
        const int a = new_id[static_cast<std::size_t>(chain[i])];
        const int b = new_id[static_cast<std::size_t>(chain[i + 1])];
        if (a >= 0 && b >= 0) subsegments.insert({std::min(a, b), std::max(a, b)});
      }
    edge_markers.assign(edge_table.num_edges(), 0);
    for (std::size_t e = 0; e < edge_table.num_edges(); ++e) {
      const int a = edge_table.edges[2 * e], b = edge_table.edges[2 * e + 1];
      edge_markers[e] = subsegments.count({std::min(a, b), std::max(a, b)}) ? 1 : 0;
    }
  }
  if (options.edges) {
    out.edges = edge_table.edges;
    out.edge_markers = edge_markers;
  }
  out.corners_per_tet = 4;
  if (options.neighbors) out.neighbors = std::move(neighbors);
  if (options.order == 2) add_second_order(out, edge_table, edge_markers);
  return out;
}

}  // namespace tetmesh::output
