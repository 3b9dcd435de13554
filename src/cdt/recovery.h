// Boundary recovery: makes every PLC segment a chain of mesh edges and every facet a union of
// marked mesh faces, adding Steiner points only where the mesh lacks them.
//
// Method. The mesh starts as the Delaunay tetrahedralization of the PLC's vertices.
//  1. Segments (segment_recovery.cpp). A subsegment that is not an edge is split, and the split
//     point inserted by Bowyer-Watson. Splits follow Shewchuk's concentric shells (a
//     subsegment with one input endpoint is split at a power-of-two distance from it), so
//     subsegments meeting at a small angle stop encroaching each other and the splitting ends
//     ("Constrained Delaunay tetrahedralizations and provably good boundary recovery", 2002,
//     sec. 5). This repeats until every subsegment is an edge: every segment is then a chain of
//     Delaunay edges of the (perturbed) vertices, so the PLC has a CDT without further points
//     (ibid., CDT theorem).
//  2. Facets, as a constrained mesh (facet_recovery.cpp). From here on a subface found in the
//     mesh is marked at once, and every insertion is constrained (it never crosses a marked
//     face, cdt_mesh.h). Each facet is triangulated in 2D (plc/triangulate_2d.h) with the
//     Steiner points of its segments. A subface that is not a mesh face is first matched by 2D
//     flips (facet_flips.cpp: cocircular facets), then recovered with its connected missing
//     region by cavity retriangulation (cavity_recovery.cpp: the tets crossing the region are
//     replaced by the Delaunay tetrahedralizations of the cavities above and below it; Si and
//     Gaertner 2005). On a mesh that is a CDT of the facets marked so far, that gives the CDT
//     with the region added (Si and Shewchuk 2014), so no Steiner point is needed. Only when
//     the cavity cannot be filled that way does the subface get a Steiner point at its
//     circumcentre, in the facet (unless that point encroaches a subsegment of the facet,
//     which is then split instead); the facet is re-triangulated with the new point.
//  Both steps repeat until a whole pass finds everything present; then every subface is
//  marked. Constrained Lawson flips (restore_delaunay.h) follow wherever an insertion or a
//  cavity may have left a face that is not locally Delaunay; -CC checks the result exactly.
//  The budget of Steiner points (-S, or a default proportional to the input) bounds the
//  loops, so every input ends: meshed or a clear error.
//  set_cavity_recovery(false) gives the older conforming method instead (every Steiner point
//  by plain Bowyer-Watson, a facet's missing subfaces refined until the Delaunay mesh has
//  them, marks only at the end): far more Steiner points on surfaces far from Delaunay (the
//  twisted prism of corpora/regressions: 954 against 9); kept for comparison in the tests.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "cdt/cavity_region.h"
#include "cdt/cdt_mesh.h"
#include "delaunay/build_delaunay.h"
#include "plc/plc.h"
#include "plc/triangulate_2d.h"
#include "report/progress.h"

namespace tetmesh::cdt {

struct Subface {
  VertexId v[3];
  int facet;  // PLC facet, or -1 when the subface was replaced
};

struct RecoveryStats {
  std::size_t steiner_on_segments = 0;
  std::size_t steiner_on_facets = 0;
  std::size_t steiner_in_volume = 0;
  std::size_t shrunk_cavities = 0;
  // Cavity retriangulation (cavity_recovery.cpp): regions recovered, the tets they got, and
  // attempts that gave up (each then fell back to a Steiner point).
  std::size_t cavities = 0, cavity_tets = 0, cavity_failures = 0;
  // Missing regions whose subfaces were replaced by the mesh's own triangulation of them.
  std::size_t region_retriangulated = 0;
  std::size_t flips23 = 0, flips32 = 0, unflippable = 0;  // restore_delaunay.h
  // Segments that are no edge of the Delaunay mesh of the vertices, those of them with an
  // empty sphere through their ends (missing only by cospherical points; segment_flips.h),
  // and the split points each group has at the end of recovery.
  std::size_t segments_missing = 0, segments_cospherical = 0;
  std::size_t steiner_on_cospherical = 0, steiner_on_other_missing = 0;
  // Subsegments recovered by flips (segment_flips.h), and the flips.
  std::size_t subsegments_flipped = 0, segment_flips23 = 0, segment_edge_removals = 0;
};

class Recovery {
 public:
  // max_steiner < 0: the default budget. `progress` (may be null) gets phases "segments" and
  // "facets" and may cancel the run.
  Recovery(const plc::Plc& plc, CdtMesh& mesh, long max_steiner,
           report::Progress* progress = nullptr);

  // Cavity mode (the default; see the header comment): off gives the conforming method.
  void set_cavity_recovery(bool on) { cavity_ = on; }
  // Flips before splits for a missing subsegment (the default; segment_flips.h).
  void set_segment_flips(bool on) { segment_flips_ = on; }

  void run();

  const std::vector<Subface>& subfaces() const { return subfaces_; }
  // The current subfaces of each facet (ids into subfaces()).
  const std::vector<std::vector<int>>& facet_subfaces() const { return facet_subfaces_; }
  // The vertex chain of each PLC segment, from its a to its b.
  const std::vector<std::vector<VertexId>>& segment_chains() const { return chains_; }
  const RecoveryStats& stats() const { return stats_; }
  // The PLC segments that bound each facet or lie inside it.
  const std::vector<std::vector<int>>& facet_segments() const { return facet_segments_; }

  // Edits after run(), for -Y (suppress_steiner.h), which takes Steiner points out again.
  // Retires the subfaces `old` of `facet` and adds `fresh` (returning their ids); the caller
  // marks the new faces in the mesh.
  std::vector<int> replace_subfaces(int facet, const std::vector<int>& old,
                                    const std::vector<std::array<VertexId, 3>>& fresh);
  // Takes vertex v out of segment's chain (its two subsegments become one).
  void remove_from_chain(int segment, VertexId v);

 private:
  // segment_recovery.cpp
  // True when it split anything; `report`: steps the "segments" phase.
  bool recover_segments(bool report = false);
  void split_subsegment(int segment, std::size_t index);
  // A missing subsegment made an edge: by flips where the mesh can stay (constrained)
  // Delaunay, else by a split. True when it split.
  bool recover_subsegment(int segment, std::size_t index);
  void count_missing_segments();       // RecoveryStats::segments_missing, _cospherical
  void count_steiner_on_missing();     // RecoveryStats::steiner_on_cospherical, _other_missing
  // facet_recovery.cpp
  void triangulate_facet(int facet);
  // The facet's vertices (sorted) projected, its subsegments and its hole points, in 2D.
  plc::Graph2d facet_graph(int facet, const std::vector<VertexId>& verts) const;
  bool recover_facets();  // true when it inserted anything
  bool refine_missing_subface(int facet, int subface);
  // facet_flips.cpp: a 2D flip of the missing subface with a neighbour that the mesh has.
  bool flip_to_mesh(int facet, int subface);
  bool mark_present_subfaces(int facet, int& missing);
  // cavity_recovery.cpp: retriangulates the cavity of the missing region around `subface`;
  // false (nothing changed) when it cannot.
  bool recover_by_cavity(int facet, int subface);
  // Makes `faces` (upward, triangulating the region) the facet's subfaces there, in place of
  // the region's, when they differ from them.
  void adopt_region_triangulation(int facet, const MissingRegion& region,
                                  const std::vector<std::array<VertexId, 3>>& faces);
  // Every subsegment's edge_key, rebuilt when a chain changed.
  const std::unordered_set<std::uint64_t>& subsegment_keys();
  // find_edge / find_face, skipped when nothing touched the item since it was last found.
  bool subsegment_present(int segment, std::size_t index);
  bool subface_present(int id, FaceHandle& h);
  void unmark_subface(int id);
  // Unmarks the facet's subfaces that p's insertion will replace: those whose circumcircle
  // holds p (in the facet's projection) and, for a split of subsegment a-b, those on a-b.
  void unmark_facet_subfaces_near(int facet, const double* p, VertexId a, VertexId b);
  void charge_steiner_point();
  // The live tets the cavity fills made and their neighbours, ascending (facet_recovery.cpp).
  std::vector<TetId> tets_near_fills() const;

  const plc::Plc& plc_;
  CdtMesh& mesh_;
  std::size_t budget_;
  report::Progress idle_progress_;
  report::Progress& progress_;
  std::size_t steiner_ = 0;
  std::vector<std::vector<VertexId>> chains_;
  // Epoch (cdt_mesh.h) at which each subsegment / subface was last seen in the mesh; -1: never.
  std::vector<std::vector<std::int64_t>> chain_seen_;
  std::vector<std::int64_t> subface_seen_;
  std::vector<std::vector<int>> facet_segments_;     // segments of each facet
  std::vector<std::vector<VertexId>> facet_points_;  // isolated and Steiner points inside
  std::vector<Subface> subfaces_;
  std::vector<char> subface_marked_;
  std::vector<std::vector<int>> facet_subfaces_;
  std::vector<char> facet_dirty_;  // needs re-triangulation
  // Marks recovered subfaces at once (constrained insertion) rather than at the end (plain
  // Delaunay insertion, so the result is a conforming Delaunay tetrahedralization). On in
  // cavity mode once the segments are recovered.
  bool protect_ = false;
  bool cavity_ = true;
  bool segment_flips_ = true;
  // Per PLC segment: 0 an edge of the first Delaunay mesh, 1 missing only by cospherical
  // points, 2 missing.
  std::vector<char> segment_missing_;
  // Constrained insertions and enlarged cavities: after any, the flips of restore_delaunay run.
  std::size_t not_cdt_steps_ = 0;
  std::vector<TetId> fill_tets_;  // every tet a cavity fill made (some replaced since)
  delaunay::DelaunayBuilder fill_builder_;  // the cavity fills' Delaunay builds
  std::unordered_set<std::uint64_t> subsegment_keys_;
  std::int64_t chains_version_ = 0, subsegment_keys_version_ = -1;  // split_subsegment bumps
  RecoveryStats stats_;
};

}  // namespace tetmesh::cdt
