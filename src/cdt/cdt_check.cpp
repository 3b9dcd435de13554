#include "cdt/cdt_check.h"

#include "predicates/predicates.h"

namespace tetmesh::cdt {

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

}  // namespace tetmesh::cdt
