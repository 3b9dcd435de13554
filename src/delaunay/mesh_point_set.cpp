// Delaunay tetrahedralization of a point set: build the DT, then the output fields.
#include "delaunay/mesh_point_set.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

#include "delaunay/build_delaunay.h"
#include "delaunay/export_tets.h"
#include "output/faces.h"
#include "output/point_set_output.h"
#include "tetmesh/error.h"

namespace tetmesh::delaunay {
namespace {

void check_points(const MeshData& in) {
  if (in.points.size() % 3 != 0) {
    throw Error(ErrorKind::Input, "input points: the coordinate array has " +
                                      std::to_string(in.points.size()) +
                                      " values, not a multiple of 3");
  }
  const std::size_t n = in.num_points();
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(in.points[3 * i + k])) {
        throw Error(ErrorKind::Input, "input points: point " +
                                          std::to_string(i + static_cast<std::size_t>(in.first_number)) +
                                          " has a coordinate that is not a finite number");
      }
}

}  // namespace

MeshData mesh_point_set(const Options& options, const MeshData& in, const LogSink& log,
                        report::Progress& progress) {
  const bool talk = !options.quiet && static_cast<bool>(log);
  check_points(in);
  if (talk) log("Delaunizing vertices...");
  progress.begin("delaunay", in.num_points());
  BuildOptions build;
  build.progress = &progress;
  DelaunayResult dt = build_delaunay(in.points.data(), in.num_points(), build);
  progress.begin("output", 0);

  std::size_t duplicates = 0;
  for (std::size_t i = 0; i < dt.duplicate_of.size(); ++i) {
    if (dt.duplicate_of[i] < 0) continue;
    ++duplicates;
    if (talk && options.verbose > 0) {
      log("Warning: point " + std::to_string(i + static_cast<std::size_t>(in.first_number)) +
          " coincides with point " +
          std::to_string(static_cast<std::size_t>(dt.duplicate_of[i]) +
                         static_cast<std::size_t>(in.first_number)) +
          "; it is left out of the tetrahedralization.");
    }
  }

  std::vector<int> tets, neighbors;
  std::vector<std::uint8_t> hull_mask;  // instead of neighbors when no output needs them
  // Two threads for big meshes when there are two cores (the arrays are the same either way).
  const unsigned threads = in.num_points() >= BuildOptions{}.parallel_min
                               ? std::min(2u, std::thread::hardware_concurrency())
                               : 1;
  std::size_t hull_faces = 0;
  if (output::needs_neighbors(options)) {
    export_and_release_tets(dt.mesh, tets, neighbors, threads);
    for (int n : neighbors) hull_faces += n < 0 ? 1 : 0;
  } else {
    export_and_release_tets(dt.mesh, tets, hull_mask, threads);
    for (std::uint8_t m : hull_mask)
      hull_faces += static_cast<std::size_t>(output::hull_face_count(m));
  }
  const std::size_t num_tets = tets.size() / 4;
  const std::size_t vertices = in.num_points() - duplicates;

  MeshData out = output::build_point_set_output(options, in, std::move(tets), std::move(neighbors),
                                                hull_mask, dt.duplicate_of);
  progress.end();
  if (talk) {
    const std::size_t faces = (4 * num_tets + hull_faces) / 2;
    // Euler's relation for a triangulated ball: V - E + F - T = 1.
    const std::size_t edges = vertices + faces - num_tets - 1;
    log("");
    log("Statistics:");
    log("");
    log("  Input points: " + std::to_string(in.num_points()));
    if (duplicates > 0) log("  Duplicate points: " + std::to_string(duplicates));
    log("");
    log("  Mesh points: " + std::to_string(out.num_points()));
    log("  Mesh tetrahedra: " + std::to_string(num_tets));
    log("  Mesh faces: " + std::to_string(faces));
    log("  Mesh edges: " + std::to_string(edges));
    log("  Convex hull faces: " + std::to_string(hull_faces));
  }
  return out;
}

}  // namespace tetmesh::delaunay
