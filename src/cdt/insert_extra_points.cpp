#include "cdt/insert_extra_points.h"

#include "delaunay/locate.h"

namespace tetmesh::cdt {

ExtraPoints insert_extra_points(CdtMesh& mesh, const Domain& domain, const std::vector<double>& xyz) {
  ExtraPoints r;
  // Which points lie in the domain is decided on the mesh before any of them goes in: the
  // region marks are per tet and only valid for that mesh.
  std::vector<std::size_t> inside;
  std::uint32_t rng = 7u;
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
    const TetId t = delaunay::locate(mesh.tets(), &xyz[i], mesh.some_real_tet(), rng);
    if (domain.region[static_cast<std::size_t>(t)] < 0)
      ++r.outside;
    else
      inside.push_back(i);
  }
  for (std::size_t i : inside) {
    const VertexId v = mesh.add_point(&xyz[i], PointKind::InVolume, static_cast<int>(i / 3));
    switch (mesh.insert_vertex(v)) {
      case InsertStatus::Inserted:
        ++r.inserted;
        continue;
      case InsertStatus::Duplicate:
        ++r.duplicate;
        break;
      case InsertStatus::LosesVertex:
        ++r.refused;
        break;
      case InsertStatus::NotVisible:
        ++r.on_facet;
        break;
    }
    mesh.drop_last_point();
  }
  return r;
}

}  // namespace tetmesh::cdt
