// The Delaunay tetrahedralization of a point array, built incrementally: BRIO + Hilbert order,
// a first non-flat tet from the leading points, then Bowyer-Watson insertion of the rest.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "delaunay/insert.h"
#include "delaunay/tet_mesh.h"
#include "report/progress.h"

namespace tetmesh::delaunay {

struct DelaunayResult {
  TetMesh mesh;
  // One per input point: -1 when the point is a vertex of the mesh, else the vertex it
  // coincides with exactly (that duplicate is left out of the triangulation).
  std::vector<VertexId> duplicate_of;
  // Insertions whose cavity had more boundary vertices than the dense edge table holds.
  std::size_t large_cavities = 0;
  // Points the two-part insertion deferred to its sequential pass (0 when sequential).
  std::size_t deferred = 0;
};

struct BuildOptions {
  // Threads for the insertion: 0 = std::thread::hardware_concurrency(), capped at 2.
  unsigned threads = 0;
  // Inputs of at least this many points are inserted in two parts (parallel_insert.h), on two
  // threads when there are; smaller ones on one thread in plain BRIO order. The result depends
  // on the input and this threshold only, never on the thread count.
  std::size_t parallel_min = 50000;
  // Told how many points are in (phase "delaunay", begun by the caller); may cancel the build.
  report::Progress* progress = nullptr;
};

// `points` (3 doubles each, finite) must outlive the result. Throws Error{Input} when there are
// fewer than 4 distinct points or all points are collinear or coplanar, and Error{Input} when
// the count does not fit 32-bit vertex ids.
DelaunayResult build_delaunay(const double* points, std::size_t num_points,
                              const BuildOptions& options = {});

// Repeated one-thread builds of small point sets (the cavity fills of facet recovery): one
// mesh and one inserter serve every build, so a build allocates nothing once their buffers
// have grown (a new mesh maps a 32 MiB chunk). The tets and their slots are those of
// build_delaunay on the same points below parallel_min; a point that coincides with an
// earlier one is left out, as there.
class DelaunayBuilder {
 public:
  DelaunayBuilder();
  DelaunayBuilder(const DelaunayBuilder&) = delete;
  DelaunayBuilder& operator=(const DelaunayBuilder&) = delete;
  // `points` must outlive the mesh, which is valid until the next build. Throws what
  // build_delaunay throws.
  const TetMesh& build(const double* points, std::size_t num_points);

 private:
  std::vector<std::uint32_t> order_;
  std::vector<double> sorted_;
  TetMesh mesh_;
  Inserter inserter_;
};

}  // namespace tetmesh::delaunay
