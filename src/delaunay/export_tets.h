// The real tets of a TetMesh as flat output arrays (ghost tets dropped, ids compacted).
#pragma once

#include <cstdint>
#include <vector>

#include "delaunay/tet_mesh.h"

namespace tetmesh::delaunay {

// tets: 4 vertex ids a tet, positively oriented, in slot order (deterministic);
// neighbors: 4 a tet, neighbour i opposite corner i as an index into `tets`, -1 on the hull.
// With threads == 2 the work is shared by two threads (same arrays).
void export_tets(const TetMesh& mesh, std::vector<int>& tets, std::vector<int>& neighbors,
                 unsigned threads = 1);

// The same, freeing the mesh's storage as it goes (peak memory about mesh + a chunk, not mesh
// + output); the mesh must not be used afterwards.
void export_and_release_tets(TetMesh& mesh, std::vector<int>& tets, std::vector<int>& neighbors,
                             unsigned threads = 1);

// The same without neighbours, for outputs that need only the hull: bit f of hull_faces[t] is
// set when face f of tet t (opposite corner f) is on the convex hull. A sixteenth of the
// memory traffic of the neighbour array.
void export_and_release_tets(TetMesh& mesh, std::vector<int>& tets,
                             std::vector<std::uint8_t>& hull_faces, unsigned threads = 1);

}  // namespace tetmesh::delaunay
