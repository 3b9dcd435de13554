// The format of a file from its extension, for library users and the Python module (the CLI
// keeps its own naming rules: -p xxx, -r xxx.1, iteration numbers).
#include <filesystem>
#include <string>

#include "tetmesh/error.h"
#include "tetmesh/io.h"

namespace tetmesh::io {
namespace {

struct Extension {
  const char* ext;
  FileFormat format;
};
constexpr Extension kExtensions[] = {
    {".node", FileFormat::Node},   {".poly", FileFormat::Poly}, {".smesh", FileFormat::Smesh},
    {".ele", FileFormat::Ele},     {".face", FileFormat::Face}, {".edge", FileFormat::Edge},
    {".neigh", FileFormat::Neigh}, {".vol", FileFormat::Vol},   {".var", FileFormat::Var},
    {".off", FileFormat::Off},     {".ply", FileFormat::Ply},   {".stl", FileFormat::Stl},
    {".mesh", FileFormat::Medit},  {".msh", FileFormat::Msh},   {".vtk", FileFormat::Vtk},
    {".vtu", FileFormat::Vtu},
};

// Lowercase extension of the file name, dot included ("" when there is none).
std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return ext;
}

bool exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string known_list() {
  std::string list;
  for (const auto& e : kExtensions) list += (list.empty() ? "" : " ") + std::string(e.ext);
  return list;
}

[[noreturn]] void unknown(const std::string& path, const char* doing) {
  throw Error(ErrorKind::Usage, path + ": cannot " + doing +
                                    ": unknown file extension (known: " + known_list() + ")");
}

// xxx.node, then the parts of the same mesh beside it that exist, in the order their readers
// need (tets before neighbours and volumes).
void read_tetgen_mesh(const std::string& base, MeshData& m) {
  read_node(base + ".node", m);
  if (exists(base + ".ele")) read_ele(base + ".ele", m);
  if (exists(base + ".face")) read_face(base + ".face", m);
  if (exists(base + ".edge")) read_edge(base + ".edge", m);
  if (exists(base + ".neigh") && !m.tets.empty()) read_neigh(base + ".neigh", m);
  if (exists(base + ".vol") && !m.tets.empty()) read_vol(base + ".vol", m);
}

}  // namespace

FileFormat format_of(const std::string& path) {
  const std::string ext = lower_extension(path);
  for (const auto& e : kExtensions)
    if (ext == e.ext) return e.format;
  return FileFormat::Unknown;
}

MeshData read_by_extension(const std::string& path) {
  MeshData m;
  const std::string base = path.substr(0, path.size() - lower_extension(path).size());
  switch (format_of(path)) {
    case FileFormat::Node:
    case FileFormat::Ele:
    case FileFormat::Face:
    case FileFormat::Edge:
    case FileFormat::Neigh:
    case FileFormat::Vol:
      // Each part names the same mesh; the asked-for one must exist even if .node is missing.
      if (!exists(path)) throw Error(ErrorKind::Io, path + ": cannot open (no such file)");
      read_tetgen_mesh(base, m);
      break;
    case FileFormat::Poly:
      read_poly(path, m);
      break;
    case FileFormat::Smesh:
      read_smesh(path, m);
      break;
    case FileFormat::Vtk:
    case FileFormat::Vtu:
      throw Error(ErrorKind::Usage, path + ": VTK files can be written but not read");
    case FileFormat::Var:
      throw Error(ErrorKind::Usage, path +
                                        ": a .var file holds constraints of a PLC; read the "
                                        ".poly or .smesh beside it, then read_var");
    case FileFormat::Off:
      read_off(path, m);
      break;
    case FileFormat::Ply:
      read_ply(path, m);
      break;
    case FileFormat::Stl:
      read_stl(path, m);
      break;
    case FileFormat::Medit:
      read_medit(path, m);
      break;
    case FileFormat::Msh:
      read_msh(path, m);
      break;
    case FileFormat::Unknown:
      unknown(path, "read");
  }
  return m;
}

void write_by_extension(const std::string& path, const MeshData& m, const WriteOptions& w) {
  switch (format_of(path)) {
    case FileFormat::Node:
      write_node(path, m, w);
      break;
    case FileFormat::Ele:
      write_ele(path, m, w);
      break;
    case FileFormat::Face:
      write_face(path, m, w);
      break;
    case FileFormat::Edge:
      write_edge(path, m, w);
      break;
    case FileFormat::Neigh:
      write_neigh(path, m, w);
      break;
    case FileFormat::Vol:
      write_vol(path, m, w);
      break;
    case FileFormat::Poly:
      write_poly(path, m, w);
      break;
    case FileFormat::Smesh:
      write_smesh(path, m, w);
      break;
    case FileFormat::Off:
      write_off(path, m, w);
      break;
    case FileFormat::Medit:
      write_medit(path, m, w);
      break;
    case FileFormat::Msh:
      write_gmsh(path, m, w);
      break;
    case FileFormat::Vtk:
      write_vtk(path, m, w);
      break;
    case FileFormat::Vtu:
      write_vtu(path, m, w);
      break;
    case FileFormat::Var:
    case FileFormat::Ply:
    case FileFormat::Stl:
      throw Error(ErrorKind::Usage, path + ": this format can be read but not written");
    case FileFormat::Unknown:
      unknown(path, "write");
  }
}

}  // namespace tetmesh::io
