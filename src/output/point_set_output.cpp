#include "output/point_set_output.h"

#include <cstddef>
#include <utility>

#include "memory/huge_pages.h"
#include "output/edges.h"
#include "output/faces.h"
#include "output/second_order.h"

namespace tetmesh::output {
namespace {

// Copies the kept input points (all, or all but the duplicates) and returns old -> new ids
// (empty when every point is kept: the ids do not change).
std::vector<int> copy_points(const MeshData& in, const std::vector<int>& duplicate_of, bool jettison,
                             MeshData& out) {
  const std::size_t n = in.num_points();
  const std::size_t na = static_cast<std::size_t>(in.num_point_attributes);
  const bool has_attributes = na > 0 && in.point_attributes.size() >= na * n;
  out.num_point_attributes = has_attributes ? in.num_point_attributes : 0;
  bool keep_all = true;
  if (jettison)
    for (std::size_t i = 0; i < n && keep_all; ++i) keep_all = duplicate_of[i] < 0;
  if (keep_all) {
    memory::reserve_huge(out.points, 3 * n);
    out.points.assign(in.points.begin(), in.points.begin() + static_cast<std::ptrdiff_t>(3 * n));
    if (has_attributes)
      out.point_attributes.assign(
          in.point_attributes.begin(),
          in.point_attributes.begin() + static_cast<std::ptrdiff_t>(na * n));
    return {};
  }
  std::vector<int> new_id(n, -1);
  memory::reserve_huge(out.points, 3 * n);
  if (has_attributes) out.point_attributes.reserve(na * n);
  int next = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (duplicate_of[i] >= 0) continue;
    new_id[i] = next++;
    out.points.insert(out.points.end(), in.points.begin() + 3 * i, in.points.begin() + 3 * i + 3);
    if (has_attributes)
      out.point_attributes.insert(out.point_attributes.end(), in.point_attributes.begin() + na * i,
                                  in.point_attributes.begin() + na * (i + 1));
  }
  return new_id;
}

}  // namespace

MeshData build_point_set_output(const Options& options, const MeshData& in, std::vector<int> tets,
                                std::vector<int> neighbors,
                                const std::vector<std::uint8_t>& hull_faces,
                                const std::vector<int>& duplicate_of) {
  MeshData out;
  out.first_number = options.zero_index ? 0 : in.first_number;
  const std::vector<int> new_id = copy_points(in, duplicate_of, options.jettison, out);
  if (!new_id.empty())
    for (int& v : tets) v = new_id[static_cast<std::size_t>(v)];

  if (needs_neighbors(options)) {
    build_faces(tets, neighbors, options.all_faces, out.trifaces, out.triface_markers);
  } else {
    build_hull_faces(tets, hull_faces, out.trifaces, out.triface_markers);
  }

  // Point markers: a nonzero input marker wins; otherwise 1 on the hull, 0 inside.
  out.point_markers.assign(out.num_points(), 0);
  for (std::size_t f = 0; f < out.triface_markers.size(); ++f)
    if (out.triface_markers[f] == 1)
      for (int k = 0; k < 3; ++k) out.point_markers[static_cast<std::size_t>(out.trifaces[3 * f + k])] = 1;
  if (in.point_markers.size() == in.num_points())
    for (std::size_t i = 0; i < in.num_points(); ++i) {
      const int id = new_id.empty() ? static_cast<int>(i) : new_id[i];
      if (id >= 0 && in.point_markers[i] != 0)
        out.point_markers[static_cast<std::size_t>(id)] = in.point_markers[i];
    }

  EdgeTable edge_table;
  std::vector<int> edge_markers;
  if (options.edges || options.order == 2) {
    edge_table = collect_edges(tets, out.num_points());
    edge_markers = boundary_edge_markers(edge_table, neighbors);
  }
  if (options.edges) {
    out.edges = edge_table.edges;
    out.edge_markers = edge_markers;
  }
  out.tets = std::move(tets);
  out.corners_per_tet = 4;
  if (options.neighbors) out.neighbors = std::move(neighbors);
  if (options.order == 2) add_second_order(out, edge_table, edge_markers);
  return out;
}

}  // namespace tetmesh::output
