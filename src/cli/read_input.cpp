#include "cli/read_input.h"

#include "tetmesh/io.h"

namespace tetmesh::cli {

MeshData read_input(const InputFiles& f, const Options& options) {
  MeshData m;
  switch (f.kind) {
    case InputKind::Node: io::read_node(f.main_path, m); break;
    case InputKind::Poly: io::read_poly(f.main_path, m); break;
    case InputKind::Smesh: io::read_smesh(f.main_path, m); break;
    case InputKind::Off: io::read_off(f.main_path, m); break;
    case InputKind::Ply: io::read_ply(f.main_path, m); break;
    case InputKind::Stl: io::read_stl(f.main_path, m); break;
    case InputKind::Medit: io::read_medit(f.main_path, m); break;
    // tetmesh meshes the points and surface, never gmsh's tets: 10-node ones by their corners,
    // so that their mid-edge nodes do not become loose points inside the volume.
    case InputKind::Gmsh: io::read_msh(f.main_path, m, io::MshTet10::ByCorners); break;
    case InputKind::Mesh:
      io::read_node(f.main_path, m);
      io::read_ele(f.ele_path, m);
      if (f.face_path) io::read_face(*f.face_path, m);
      if (f.edge_path) io::read_edge(*f.edge_path, m);
      if (f.vol_path) io::read_vol(*f.vol_path, m);
      break;
  }
  if (f.var_path && (options.quality || options.plc)) io::read_var(*f.var_path, m);
  if (f.add_node_path) io::read_add_node(*f.add_node_path, m);
  return m;
}

}  // namespace tetmesh::cli
