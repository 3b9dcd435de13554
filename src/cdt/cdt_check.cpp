#include "cdt/cdt_check.h"

#include <algorithm>
#include <vector>

#include "io/c_number.h"
#include "plc/plc_text.h"
#include "predicates/predicates.h"

namespace tetmesh::cdt {
namespace {

// "input point 5" (numbered as in the file) or "Steiner point (0.5, 0.25, 1)".
std::string vertex_text(const CdtMesh& mesh, const plc::Plc& plc, VertexId v) {
  if (static_cast<std::size_t>(v) < mesh.num_input_points())
    return "input point " +
           std::to_string(plc.input_of_vertex[static_cast<std::size_t>(v)] + plc.first_number);
  const double* p = mesh.point(v);
  return "Steiner point (" + io::c_number(p[0], 'g', 17) + ", " + io::c_number(p[1], 'g', 17) +
         ", " + io::c_number(p[2], 'g', 17) + ")";
}

std::string facet_text(const plc::Plc& plc, int facet) {
  const int input = plc.facets[static_cast<std::size_t>(facet)].input_facet;
  return "facet " + std::to_string(input + plc.first_number) +
         plc::facet_place_note(plc.sources, input);
}

}  // namespace

CdtCheck check_constrained_delaunay(const CdtMesh& mesh, const Domain& domain) {
  CdtCheck r;
  const delaunay::TetMesh& tm = mesh.tets();
  for (std::size_t t = 0; t < domain.region.size(); ++t) {
    if (domain.region[t] < 0) continue;
    const TetId id = static_cast<TetId>(t);
    const VertexId* c = tm.vertices(id);
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = delaunay::face_handle(id, f);
      if (mesh.face_mark(h) != kNoSubface) continue;
      const FaceHandle across = tm.neighbor(h);
      const TetId u = delaunay::tet_of(across);
      if (domain.region[static_cast<std::size_t>(u)] < 0 || u < id) continue;
      const VertexId apex = tm.vertices(u)[delaunay::face_of(across)];
      ++r.checked_faces;
      // Our tets are positive with orient3d < 0 (tet_mesh.h): swap two corners for insphere.
      const double s = predicates::insphere(mesh.point(c[1]), mesh.point(c[0]), mesh.point(c[2]),
                                            mesh.point(c[3]), mesh.point(apex));
      if (s <= 0) continue;
      if (r.violations++ == 0)
        r.first = "the face opposite corner " + std::to_string(f) + " of a tet is not locally " +
                  "Delaunay: vertex " + std::to_string(apex) + " lies inside its circumsphere";
    }
  }
  return r;
}

BoundarySteinerCheck check_boundary_steiner(const CdtMesh& mesh, const plc::Plc& plc,
                                            const Recovery& recovery, const Domain& domain,
                                            int level) {
  BoundarySteinerCheck r;
  const delaunay::TetMesh& tm = mesh.tets();
  auto kept = [&](TetId t) { return domain.region[static_cast<std::size_t>(t)] >= 0; };
  auto steiner = [&](VertexId v) { return static_cast<std::size_t>(v) >= mesh.num_input_points(); };
  auto facet_of = [&](FaceHandle h) {
    return recovery.subfaces()[static_cast<std::size_t>(mesh.face_mark(h))].facet;
  };
  std::vector<char> protect(plc.facets.size(), level >= 2 ? 1 : 0);
  for (std::size_t t = 0; t < domain.region.size() && level < 2; ++t) {
    if (!kept(static_cast<TetId>(t))) continue;
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = delaunay::face_handle(static_cast<TetId>(t), f);
      if (mesh.face_mark(h) == kNoSubface || kept(delaunay::tet_of(tm.neighbor(h)))) continue;
      const int facet = facet_of(h);
      if (facet >= 0) protect[static_cast<std::size_t>(facet)] = 1;
    }
  }
  for (std::size_t t = 0; t < domain.region.size(); ++t) {
    const TetId id = static_cast<TetId>(t);
    if (!kept(id)) continue;
    const VertexId* c = tm.vertices(id);
    for (int f = 0; f < 4; ++f) {
      const FaceHandle h = delaunay::face_handle(id, f);
      if (mesh.face_mark(h) == kNoSubface) continue;
      const TetId u = delaunay::tet_of(tm.neighbor(h));
      if (kept(u) && u < id) continue;  // once per face
      const int facet = facet_of(h);
      if (facet < 0 || !protect[static_cast<std::size_t>(facet)]) continue;
      ++r.faces;
      VertexId corner[3];
      for (int k = 0, n = 0; k < 4; ++k)
        if (k != f) corner[n++] = c[k];
      const VertexId* bad = std::find_if(corner, corner + 3, steiner);
      if (bad == corner + 3 || r.violations++ > 0) continue;
      r.first = vertex_text(mesh, plc, *bad) + " is a corner of the face (" +
                vertex_text(mesh, plc, corner[0]) + ", " + vertex_text(mesh, plc, corner[1]) +
                ", " + vertex_text(mesh, plc, corner[2]) + ") on " + facet_text(plc, facet);
    }
  }
  for (std::size_t s = 0; s < plc.segments.size(); ++s) {
    const plc::Segment& seg = plc.segments[s];
    const auto facet = std::find_if(seg.facets.begin(), seg.facets.end(),
                                    [&](int f) { return protect[static_cast<std::size_t>(f)]; });
    if (facet == seg.facets.end()) continue;
    const std::vector<VertexId>& chain = recovery.segment_chains()[s];
    for (std::size_t i = 1; i < chain.size(); ++i) {
      ++r.segment_edges;
      const VertexId a = chain[i - 1], b = chain[i];
      if (!steiner(a) && !steiner(b)) continue;
      if (r.violations++ > 0) continue;
      r.first = vertex_text(mesh, plc, steiner(a) ? a : b) + " splits the segment from " +
                vertex_text(mesh, plc, seg.a) + " to " + vertex_text(mesh, plc, seg.b) + " of " +
                facet_text(plc, *facet);
    }
  }
  return r;
}

}  // namespace tetmesh::cdt
