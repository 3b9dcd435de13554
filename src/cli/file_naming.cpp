#include "cli/file_naming.h"

#include <filesystem>

#include "tetmesh/error.h"

namespace tetmesh::cli {
namespace fs = std::filesystem;
namespace {

bool exists(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

// Extensions compare case-insensitively: "part.STL" is an STL file.
bool ends_with_extension(const std::string& s, const std::string& ext) {
  if (s.size() < ext.size()) return false;
  for (std::size_t i = 0; i < ext.size(); ++i) {
    char c = s[s.size() - ext.size() + i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != ext[i]) return false;
  }
  return true;
}

struct KnownExtension {
  const char* ext;
  InputKind kind;
};
constexpr KnownExtension kExtensions[] = {
    {".node", InputKind::Node}, {".poly", InputKind::Poly}, {".smesh", InputKind::Smesh},
    {".off", InputKind::Off},   {".ply", InputKind::Ply},   {".stl", InputKind::Stl},
    {".mesh", InputKind::Medit}, {".msh", InputKind::Gmsh},   {".ele", InputKind::Mesh},
};

// Splits a known extension off `name`; returns false when it has none we know.
bool split_extension(const std::string& name, std::string& base, InputKind& kind) {
  for (const auto& e : kExtensions) {
    if (ends_with_extension(name, e.ext) && name.size() > std::string(e.ext).size()) {
      base = name.substr(0, name.size() - std::string(e.ext).size());
      kind = e.kind;
      return true;
    }
  }
  return false;
}

std::optional<std::string> if_exists(const std::string& path) {
  if (exists(path)) return path;
  return std::nullopt;
}

void require(const std::string& path, const char* role) {
  if (!exists(path)) throw Error(ErrorKind::Io, path + ": cannot open " + role + " (no such file)");
}

}  // namespace

std::string next_iteration_name(const std::string& base) {
  std::size_t dot = base.find_last_of('.');
  std::size_t slash = base.find_last_of('/');
  bool has_number = dot != std::string::npos && dot + 1 < base.size() &&
                    (slash == std::string::npos || dot > slash) && dot > 0;
  if (has_number) {
    for (std::size_t i = dot + 1; i < base.size(); ++i)
      if (base[i] < '0' || base[i] > '9') has_number = false;
  }
  if (!has_number || base.size() - dot - 1 > 9) return base + ".1";
  long number = std::stol(base.substr(dot + 1));
  return base.substr(0, dot) + "." + std::to_string(number + 1);
}

InputFiles resolve_files(const std::string& input_name, const Options& options) {
  if (input_name.empty()) throw Error(ErrorKind::Usage, "no input file given");
  InputFiles f;
  std::string base;
  InputKind kind = InputKind::Node;
  const bool has_ext = split_extension(input_name, base, kind);

  if (options.refine) {
    if (options.no_iteration)
      throw Error(ErrorKind::Usage, "-I cannot be used with -r: it would overwrite the input mesh");
    if (has_ext && kind != InputKind::Node && kind != InputKind::Mesh && kind != InputKind::Medit)
      throw Error(ErrorKind::Usage, input_name + ": -r reads a mesh (.node/.ele or .mesh)");
    if (!has_ext) base = input_name;
    if (has_ext && kind == InputKind::Medit) {
      f.kind = InputKind::Medit;
      f.main_path = input_name;
      require(f.main_path, "the input mesh");
    } else {
      f.kind = InputKind::Mesh;
      f.main_path = base + ".node";
      f.ele_path = base + ".ele";
      require(f.main_path, "the input mesh's nodes");
      require(f.ele_path, "the input mesh's tetrahedra");
      f.face_path = if_exists(base + ".face");
      f.edge_path = if_exists(base + ".edge");
      if (options.varying_volume) f.vol_path = if_exists(base + ".vol");
    }
  } else if (options.plc) {
    if (!has_ext) {
      base = input_name;
      if (exists(base + ".poly")) {
        kind = InputKind::Poly;
        f.main_path = base + ".poly";
      } else if (exists(base + ".smesh")) {
        kind = InputKind::Smesh;
        f.main_path = base + ".smesh";
      } else {
        throw Error(ErrorKind::Io, input_name + ": found neither " + base + ".poly nor " + base +
                                       ".smesh");
      }
    } else {
      if (kind == InputKind::Node || kind == InputKind::Mesh)
        throw Error(ErrorKind::Usage, input_name +
                                          ": -p needs a PLC (.poly .smesh .off .ply .stl .mesh .msh)");
      f.main_path = input_name;
      require(f.main_path, "the input PLC");
    }
    f.kind = kind;
  } else {
    if (!has_ext) {
      base = input_name;
      kind = InputKind::Node;
      f.main_path = base + ".node";
    } else {
      if (kind == InputKind::Mesh)
        throw Error(ErrorKind::Usage, input_name + ": an .ele file is read with -r");
      f.main_path = input_name;
    }
    f.kind = kind;
    require(f.main_path, "the input");
  }

  f.base = base;
  if (options.plc || options.refine) f.var_path = if_exists(base + ".var");
  if (options.insert_points) {
    f.add_node_path = base + "-a.node";
    require(*f.add_node_path, "the points to insert (-i)");
  }
  f.output_base = options.no_iteration ? base : next_iteration_name(base);
  return f;
}

std::vector<std::string> input_paths(const InputFiles& f) {
  std::vector<std::string> paths{f.main_path};
  if (!f.ele_path.empty()) paths.push_back(f.ele_path);
  for (const auto* p : {&f.face_path, &f.edge_path, &f.vol_path, &f.var_path, &f.add_node_path})
    if (*p) paths.push_back(**p);
  // .poly/.smesh with 0 points read the .node beside them.
  if (f.kind == InputKind::Poly || f.kind == InputKind::Smesh) paths.push_back(f.base + ".node");
  return paths;
}

}  // namespace tetmesh::cli
