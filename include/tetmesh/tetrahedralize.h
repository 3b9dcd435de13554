// tetmesh::tetrahedralize — the library entry point (manual section 5.2).
#pragma once

#include <functional>
#include <string_view>

#include "tetmesh/mesh_data.h"
#include "tetmesh/options.h"

namespace tetmesh {

// Receives progress and statistics lines (without trailing newline). The library never writes
// to stdout/stderr itself; -Q means the sink is not called, -V adds detail.
using LogSink = std::function<void(std::string_view line)>;

// Receives the run's progress: the phase under way and the fraction of it done, in [0, 1].
// Phases, in order: for PLCs "plc" (checking facets and intersections) first; "delaunay";
// for PLCs "segments", "facets" and "regions" (carving); then "output". Each phase starts with fraction 0, is reported at most
// about every 1%, and ends with 1. Called on the thread that called tetrahedralize(). Return
// false to cancel: the run stops soon after and tetrahedralize() throws Error{Cancelled}.
using ProgressCallback = std::function<bool(std::string_view phase, double fraction)>;

// Meshes `in` as the switches say and returns the output mesh.
//   switches  TetGen switch string, leading '-' optional ("pq1.414a0.1", "-nfe").
//   in        points (and facets, holes, regions for -p; tets for -r), 0-based indices.
// Output: points (with attributes and markers), tets (corners_per_tet 4 or 10), tet
// attributes, trifaces (hull or boundary faces; all faces with -f) with markers, edges with
// -e, neighbors with -n. first_number is the input's unless -z. Throws tetmesh::Error.
// The file-related switches (I, g, G, O, N, E, F) have no effect here, as in TetGen.
MeshData tetrahedralize(std::string_view switches, const MeshData& in, const LogSink& log = {},
                        const ProgressCallback& progress = {});
MeshData tetrahedralize(const Options& options, const MeshData& in, const LogSink& log = {},
                        const ProgressCallback& progress = {});

}  // namespace tetmesh
