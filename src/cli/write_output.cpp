#include "cli/write_output.h"

#include <filesystem>

#include "tetmesh/error.h"
#include "tetmesh/io.h"

namespace tetmesh::cli {
namespace fs = std::filesystem;

std::vector<OutputFile> planned_outputs(const InputFiles& f, const Options& o, const MeshData&) {
  using F = OutputFile::Format;
  const std::string& b = f.output_base;
  std::vector<OutputFile> files;
  // -I writes no .node: there would be no other record of the points than the input file.
  if (!o.no_node && !o.no_iteration) files.push_back({b + ".node", F::Node});
  if (!o.no_ele) files.push_back({b + ".ele", F::Ele});
  if (!o.no_face) files.push_back({b + ".face", F::Face});
  if (o.edges) files.push_back({b + ".edge", F::Edge});
  if (o.neighbors) files.push_back({b + ".neigh", F::Neigh});
  if (o.medit) files.push_back({b + ".mesh", F::Medit});
  if (o.gid) {  // the manual's two Gid files: the tets and the surface
    files.push_back({b + ".msh", F::Gid});
    files.push_back({b + ".face.msh", F::GidFaces});
  }
  if (o.gmsh) files.push_back({b + ".msh", F::Gmsh});
  if (o.geomview) files.push_back({b + ".off", F::Off});
  if (o.vtk == 1) files.push_back({b + ".vtk", F::Vtk});
  if (o.vtk == 2) files.push_back({b + ".vtu", F::Vtu});
  return files;
}

void check_no_overwrite(const InputFiles& f, const std::vector<OutputFile>& outputs) {
  for (const auto& in : input_paths(f)) {
    std::error_code ec;
    fs::path a = fs::weakly_canonical(in, ec);
    if (ec) continue;
    for (const auto& o : outputs) {
      fs::path b = fs::weakly_canonical(o.path, ec);
      if (!ec && a == b)
        throw Error(ErrorKind::Usage, "refusing to overwrite the input file " + in +
                                          " (choose other switches, e.g. without -I)");
    }
  }
}

void write_outputs(const std::vector<OutputFile>& outputs, const Options& o, const MeshData& out,
                   const std::string& command_line,
                   const std::function<void(const std::string&)>& announce) {
  io::WriteOptions w;
  w.first_number = o.zero_index ? 0 : out.first_number;
  w.markers = !o.no_boundary_markers;
  w.command_line = command_line;
  using F = OutputFile::Format;
  for (const auto& file : outputs) {
    if (announce) announce("Writing " + file.path + ".");
    switch (file.format) {
      case F::Node: io::write_node(file.path, out, w); break;
      case F::Ele: io::write_ele(file.path, out, w); break;
      case F::Face: io::write_face(file.path, out, w); break;
      case F::Edge: io::write_edge(file.path, out, w); break;
      case F::Neigh: io::write_neigh(file.path, out, w); break;
      case F::Medit: io::write_medit(file.path, out, w); break;
      case F::Gid: io::write_gid(file.path, out, w); break;
      case F::GidFaces: io::write_gid_faces(file.path, out, w); break;
      case F::Gmsh: io::write_gmsh(file.path, out, w); break;
      case F::Off: io::write_off(file.path, out, w); break;
      case F::Vtk: io::write_vtk(file.path, out, w); break;
      case F::Vtu: io::write_vtu(file.path, out, w); break;
    }
  }
}

}  // namespace tetmesh::cli
