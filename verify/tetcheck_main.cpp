// tetcheck — validates a tetrahedral mesh (TetGen files from any tool) with tetverify.
//   tetcheck MESHBASE [--input X.node | --plc X.poly|.smesh|.off|.stl|.ply|.mesh|.msh] [--delaunay]
//            [--cdt] [--regions] [--distinct-regions] [--bounds] [--quality Q] [--max-volume A]
//            [--tolerance T] [--steiner-ulps N] [--no-merge] [--no-boundary-steiner]
//            [--no-facet-steiner] [--checks NAME,...]
//            [--html REPORT.html [--cut AXIS[=POS]]]
// Reads MESHBASE.node and MESHBASE.ele, and MESHBASE.face / .neigh / .vol when they exist; or
// a Medit volume mesh MESHBASE.mesh (its Triangles become the listed faces with their refs);
// or a gmsh volume mesh MESHBASE.msh (its triangles likewise, when they cover the boundary).
// Exit status: 0 every check passed, 1 a check failed, 2 bad usage or unreadable input.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "html_report.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"
#include "tetverify/verify_mesh.h"

namespace {

constexpr int kExitPassed = 0;
constexpr int kExitFailed = 1;
constexpr int kExitUnreadable = 2;

const char* const kUsage =
    "usage: tetcheck MESHBASE [--input X.node | --plc X.poly] [--delaunay | --cdt] [--regions]\n"
    "                [--distinct-regions] [--bounds] [--quality Q] [--max-volume A] [--json]\n"
    "                [--timing] [--max-offenders N] [--tolerance T] [--steiner-ulps N]\n"
    "                [--no-merge] [--no-boundary-steiner | --no-facet-steiner]\n"
    "                [--checks NAME,NAME...] [--html FILE [--cut AXIS[=POS]]]\n"
    "  reads MESHBASE.node, MESHBASE.ele and, when present, MESHBASE.face, .neigh and .vol;\n"
    "  or the Medit volume mesh MESHBASE.mesh, or the gmsh volume mesh MESHBASE.msh\n"
    "  --input X.node  the point set the mesh was made from (default: the mesh's own points)\n"
    "  --plc X         the PLC the mesh was made from (.poly .smesh .off .stl .ply .mesh .msh;\n"
    "                  X.var beside it is read too): checks conformity, segments and face\n"
    "                  markers\n"
    "  --delaunay      also check that the mesh is the Delaunay tetrahedralization\n"
    "  --cdt           with --plc: faces on no facet are locally Delaunay (not after -q)\n"
    "  --regions       with --plc: one attribute per region, region points, holes empty\n"
    "  --distinct-regions  with --regions: every region a distinct nonzero attribute (-AA)\n"
    "  --bounds        .vol per-tet bounds, region volume bounds, .var area/length bounds\n"
    "  --quality Q     check radius-edge ratio <= Q for every tet (exactly)\n"
    "  --max-volume A  check tet volume <= A (exactly)\n"
    "  --tolerance T   with --plc: points may lie T x (input box diagonal) off their facet or\n"
    "                  segment; facets planar only within that are accepted, and adjacent\n"
    "                  coplanar-within-T facets whose shared edge the mesh dropped count as\n"
    "                  merged (tetgen without -M). The conformity note lists the merged\n"
    "                  facets and how far the boundary moved from the input facets\n"
    "  --steiner-ulps N  without --tolerance: how far Steiner points (mesh vertices at no\n"
    "                  input point) may lie off their facet or segment, in ulps of the\n"
    "                  input's largest |coordinate| (default 8); input points stay exact\n"
    "  --no-merge      with --plc: the mesh kept every input facet apart (tetmesh/tetgen -M);\n"
    "                  by default exactly coplanar neighbours with one marker are checked as\n"
    "                  one facet and the edges between them are not required\n"
    "  --no-boundary-steiner  with --plc: the mesh was made with -Y: no face or segment\n"
    "                  edge of a facet bounding the domain has a Steiner point (a vertex at\n"
    "                  no input point) as a corner\n"
    "  --no-facet-steiner  with --plc: the same on every facet and segment (-YY)\n"
    "  --checks A,B    run and report only these checks, e.g. --checks regions,holes\n"
    "                  (naming one turns its group on: regions, cdt, delaunay, bounds,\n"
    "                  boundary_steiner)\n"
    "  --json          print the results as JSON\n"
    "  --max-offenders N  offending items listed per check (default 10)\n"
    "  --timing        print the time spent reading and in each check to stderr\n"
    "  --html FILE     also write a self-contained HTML report: verdict, checks with their\n"
    "                  culprits, quality histograms and a planar cut through the mesh\n"
    "  --cut AXIS[=POS]  with --html: cut normal to x, y or z, at POS (default: through the\n"
    "                  first culprit or the box centre, normal to the box's thinnest side)\n"
    "exit status: 0 all checks pass, 1 a check fails, 2 bad usage or unreadable input\n";

bool exists(const std::string& path) { return std::ifstream(path).good(); }

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() > e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

// The PLC file by its extension (the library's by-extension reader), and X.var beside it.
void read_plc(const std::string& path, tetmesh::MeshData& plc) {
  using tetmesh::io::FileFormat;
  switch (tetmesh::io::format_of(path)) {
    case FileFormat::Poly: case FileFormat::Smesh: case FileFormat::Off: case FileFormat::Stl:
    case FileFormat::Ply: case FileFormat::Medit: case FileFormat::Msh:
      break;
    default:
      throw std::runtime_error(path + ": unknown PLC format (want .poly .smesh .off .stl .ply .mesh .msh)");
  }
  // A .msh PLC as tetmesh reads it: 10-node tets by their corners (their mid-edge nodes are
  // not points of the PLC).
  if (tetmesh::io::format_of(path) == FileFormat::Msh)
    tetmesh::io::read_msh(path, plc, tetmesh::io::MshTet10::ByCorners);
  else
    plc = tetmesh::io::read_by_extension(path);
  const std::string stem = path.substr(0, path.rfind('.'));
  if (exists(stem + ".var")) tetmesh::io::read_var(stem + ".var", plc);
}

// A Medit volume mesh: its Triangles (read as facets) become the listed faces.
void read_medit_mesh(const std::string& path, tetmesh::MeshData& mesh) {
  tetmesh::io::read_medit(path, mesh);
  for (std::size_t f = 0; f < mesh.facets.size(); ++f)
    for (const std::vector<int>& poly : mesh.facets[f].polygons)
      if (poly.size() == 3) {
        mesh.trifaces.insert(mesh.trifaces.end(), poly.begin(), poly.end());
        mesh.triface_markers.push_back(f < mesh.facet_markers.size() ? mesh.facet_markers[f] : 0);
      }
  mesh.facets.clear();
  mesh.facet_markers.clear();
}

// A gmsh volume mesh: its triangles become the listed faces when they include every boundary
// face of the tets. gmsh writes all of them when every boundary surface is in a physical group
// (or there are no groups); a partial set only says which groups were chosen, so it is
// dropped with a note rather than failing the trifaces check.
void read_gmsh_mesh(const std::string& path, tetmesh::MeshData& mesh) {
  tetmesh::io::read_msh(path, mesh);
  using Face = std::array<int, 3>;
  auto key = [](int a, int b, int c) {
    Face k{a, b, c};
    std::sort(k.begin(), k.end());
    return k;
  };
  std::vector<Face> triangles;
  for (const tetmesh::Facet& f : mesh.facets)
    for (const std::vector<int>& p : f.polygons)
      if (p.size() == 3) triangles.push_back(key(p[0], p[1], p[2]));
  std::sort(triangles.begin(), triangles.end());
  // Boundary faces: faces of exactly one tet (indices are checked later; skip bad ones here).
  // Sorted arrays, not a std::map: reading a 560 000-tet .msh took 12.6 s with a map, 1.6 s so.
  std::vector<Face> faces;
  const int k = mesh.corners_per_tet;
  const int np = static_cast<int>(mesh.num_points());
  faces.reserve(4 * mesh.num_tets());
  for (std::size_t t = 0; t < mesh.num_tets(); ++t) {
    const int* c = &mesh.tets[t * k];
    if (std::any_of(c, c + 4, [&](int v) { return v < 0 || v >= np; })) continue;
    faces.push_back(key(c[1], c[2], c[3]));
    faces.push_back(key(c[0], c[2], c[3]));
    faces.push_back(key(c[0], c[1], c[3]));
    faces.push_back(key(c[0], c[1], c[2]));
  }
  std::sort(faces.begin(), faces.end());
  long long boundary = 0, covered = 0;
  for (std::size_t a = 0, b = 0; a < faces.size(); a = b) {
    for (b = a + 1; b < faces.size() && faces[b] == faces[a]; ++b) {
    }
    if (b - a == 1) {
      ++boundary;
      covered += std::binary_search(triangles.begin(), triangles.end(), faces[a]) ? 1 : 0;
    }
  }
  if (covered == boundary) {
    for (std::size_t f = 0; f < mesh.facets.size(); ++f)
      for (const std::vector<int>& poly : mesh.facets[f].polygons)
        if (poly.size() == 3) {
          mesh.trifaces.insert(mesh.trifaces.end(), poly.begin(), poly.end());
          mesh.triface_markers.push_back(mesh.facet_markers[f]);
        }
  } else if (!triangles.empty()) {
    std::cerr << "tetcheck: note: " << path << ": its triangles cover " << covered << " of the "
              << boundary << " boundary faces; they are not checked as the mesh's faces\n";
  }
  mesh.facets.clear();
  mesh.facet_markers.clear();
}

std::string strip_suffix(std::string base) {
  for (const char* ext : {".node", ".ele"}) {
    std::string e = ext;
    if (base.size() > e.size() && base.compare(base.size() - e.size(), e.size(), e) == 0)
      return base.substr(0, base.size() - e.size());
  }
  return base;
}

bool parse_positive(const char* text, double* out) {
  char* end = nullptr;
  double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(v > 0)) return false;
  *out = v;
  return true;
}

// Every check by name, and the group a name turns on (tetcheck --checks).
struct CheckName {
  const char* name;
  enum Group { kValidity, kPlc, kCdt, kRegions, kDelaunay, kQuality, kVolume, kBounds, kSteiner } group;
};
const CheckName kChecks[] = {
    {"indices", CheckName::kValidity},        {"orientation", CheckName::kValidity},
    {"face_sharing", CheckName::kValidity},   {"closed_boundary", CheckName::kValidity},
    {"neighbors", CheckName::kValidity},      {"trifaces", CheckName::kValidity},
    {"volume", CheckName::kValidity},         {"conformity", CheckName::kPlc},
    {"segments", CheckName::kPlc},            {"face_markers", CheckName::kPlc},
    {"constrained_delaunay", CheckName::kCdt}, {"regions", CheckName::kRegions},
    {"holes", CheckName::kRegions},           {"delaunay", CheckName::kDelaunay},
    {"vertex_set", CheckName::kDelaunay},     {"convex_hull", CheckName::kDelaunay},
    {"cgal_identity", CheckName::kDelaunay},  {"radius_edge", CheckName::kQuality},
    {"max_volume", CheckName::kVolume},       {"tet_volume_bounds", CheckName::kBounds},
    {"region_volume", CheckName::kBounds},    {"facet_area", CheckName::kBounds},
    {"segment_length", CheckName::kBounds},   {"boundary_steiner", CheckName::kSteiner}};

// Splits "a,b" into names, checks each and turns its group on. Empty string: fine.
std::string select_checks(const std::string& list, tetverify::VerifyRequest& req) {
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = std::min(list.find(',', start), list.size());
    std::string name = list.substr(start, end - start);
    start = end + 1;
    const CheckName* found = nullptr;
    for (const CheckName& c : kChecks)
      if (name == c.name) found = &c;
    if (!found) return "unknown check '" + name + "' in --checks";
    req.checks.push_back(name);
    if (found->group == CheckName::kCdt) req.cdt = true;
    if (found->group == CheckName::kRegions) req.regions = true;
    if (found->group == CheckName::kDelaunay) req.delaunay = true;
    if (found->group == CheckName::kBounds) req.size_bounds = true;
    if (found->group == CheckName::kSteiner && req.boundary_steiner == 0) req.boundary_steiner = 1;
    if (found->group == CheckName::kQuality && !(req.max_radius_edge > 0))
      return "--checks radius_edge needs --quality Q";
    if (found->group == CheckName::kVolume && !(req.max_volume > 0))
      return "--checks max_volume needs --max-volume A";
  }
  return "";
}

// The command as typed, for the report (arguments with spaces or quotes single-quoted).
std::string command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    std::string a = i == 0 ? "tetcheck" : argv[i];
    bool plain = !a.empty() && a.find_first_of(" \t'\"\\$`") == std::string::npos;
    if (!plain) {
      std::string q = "'";
      for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      a = q + "'";
    }
    s += (i ? " " : "") + a;
  }
  return s;
}

int usage_error(const std::string& why) {
  std::cerr << "tetcheck: " << why << "\n" << kUsage;
  return kExitUnreadable;
}

}  // namespace

int main(int argc, char** argv) {
  std::string base, input_path, plc_path, checks, html_path;
  tetreport::CutPlane cut;
  bool cut_axis_given = false, cut_position_given = false;
  bool checks_given = false;
  bool json = false, timing = false;
  tetverify::VerifyRequest req;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return kExitPassed;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--timing") {
      timing = true;
    } else if (a == "--html") {
      const char* v = value();
      if (!v) return usage_error("--html needs a file");
      html_path = v;
    } else if (a == "--cut") {
      const char* v = value();
      if (!v) return usage_error("--cut needs an axis, e.g. --cut z or --cut z=0.5");
      std::string why = tetreport::parse_cut(v, &cut, &cut_position_given);
      if (!why.empty()) return usage_error(why);
      cut_axis_given = true;
    } else if (a == "--delaunay") {
      req.delaunay = true;
    } else if (a == "--cdt") {
      req.cdt = true;
    } else if (a == "--regions") {
      req.regions = true;
    } else if (a == "--distinct-regions") {
      req.regions = true;
      req.region_attribute_mode = 2;
    } else if (a == "--bounds") {
      req.size_bounds = true;
    } else if (a == "--plc") {
      const char* v = value();
      if (!v) return usage_error("--plc needs a file");
      plc_path = v;
    } else if (a == "--input") {
      const char* v = value();
      if (!v) return usage_error("--input needs a file");
      input_path = v;
    } else if (a == "--max-offenders") {
      double n = 0;
      const char* v = value();
      if (!v || !parse_positive(v, &n) || n != static_cast<double>(static_cast<long>(n)))
        return usage_error("--max-offenders needs a positive whole number");
      req.max_offenders = static_cast<std::size_t>(n);
    } else if (a == "--checks") {
      const char* v = value();
      if (!v) return usage_error("--checks needs a list of check names");
      checks = v;
      checks_given = true;
    } else if (a == "--no-merge") {
      req.merge_coplanar = false;
    } else if (a == "--no-boundary-steiner" || a == "--no-facet-steiner") {
      req.boundary_steiner = std::max(req.boundary_steiner, a == "--no-facet-steiner" ? 2 : 1);
    } else if (a == "--tolerance" || a == "--steiner-ulps") {
      const char* v = value();
      double* target = a == "--tolerance" ? &req.tolerance : &req.steiner_ulps;
      if (!v || !parse_positive(v, target)) return usage_error(a + " needs a positive number");
    } else if (a == "--quality" || a == "--max-volume") {
      const char* v = value();
      double* target = a == "--quality" ? &req.max_radius_edge : &req.max_volume;
      if (!v || !parse_positive(v, target)) return usage_error(a + " needs a positive number");
    } else if (!a.empty() && a[0] == '-') {
      return usage_error("unknown option " + a);
    } else if (base.empty()) {
      base = strip_suffix(a);
    } else {
      return usage_error("more than one MESHBASE given");
    }
  }
  if (base.empty()) return usage_error("no MESHBASE given");
  if (!input_path.empty() && !plc_path.empty()) return usage_error("give --input or --plc, not both");
  if (checks_given) {
    std::string why = select_checks(checks, req);
    if (!why.empty()) return usage_error(why);
  }
  if ((req.cdt || req.regions) && plc_path.empty())
    return usage_error("--cdt and --regions need --plc");
  if (req.boundary_steiner > 0 && plc_path.empty())
    return usage_error("--no-boundary-steiner and --no-facet-steiner need --plc");
  if (req.tolerance > 0 && plc_path.empty()) return usage_error("--tolerance needs --plc");
  if (cut_axis_given && html_path.empty()) return usage_error("--cut needs --html");

  tetmesh::MeshData mesh, input;
  std::vector<std::string> files;  // for the report
  auto start = std::chrono::steady_clock::now();
  try {
    if (ends_with(base, ".mesh")) {
      read_medit_mesh(base, mesh);
      files.push_back(base);
    } else if (ends_with(base, ".msh")) {
      read_gmsh_mesh(base, mesh);
      files.push_back(base);
    } else {
      files = {base + ".node", base + ".ele"};
      for (const char* ext : {".face", ".neigh", ".vol"})
        if (exists(base + ext)) files.push_back(base + ext);
      std::vector<std::string> warnings;  // e.g. point numbers out of sequence (TetGen reads
      tetmesh::io::read_node(base + ".node", mesh, warnings);  // points in file order)
      for (const std::string& w : warnings) std::cerr << "tetcheck: warning: " << w << "\n";
      tetmesh::io::read_ele(base + ".ele", mesh);
      if (exists(base + ".face")) tetmesh::io::read_face(base + ".face", mesh);
      if (exists(base + ".neigh")) tetmesh::io::read_neigh(base + ".neigh", mesh);
      if (exists(base + ".vol")) tetmesh::io::read_vol(base + ".vol", mesh);
    }
    if (!input_path.empty()) tetmesh::io::read_node(input_path, input), files.push_back(input_path);
    if (!plc_path.empty()) read_plc(plc_path, input), files.push_back(plc_path);
  } catch (const std::exception& e) {
    std::cerr << "tetcheck: cannot read the mesh: " << e.what() << "\n";
    return kExitUnreadable;
  }

  // Opened before the checks run, so an unwritable path fails before a long verification.
  std::ofstream html_out;
  if (!html_path.empty()) {
    html_out.open(html_path, std::ios::binary);
    if (!html_out) {
      std::cerr << "tetcheck: cannot write the report " << html_path << "\n";
      return kExitUnreadable;
    }
  }
  auto read = std::chrono::steady_clock::now();
  std::vector<tetverify::CheckResult> results;
  try {
    results = tetverify::verify_mesh(mesh, input_path.empty() && plc_path.empty() ? nullptr : &input,
                                     req);
  } catch (const tetmesh::Error& e) {  // what cannot be verified (coordinates too large)
    std::cerr << "tetcheck: " << e.what() << "\n";
    return kExitUnreadable;
  }
  auto done = std::chrono::steady_clock::now();
  if (timing) {
    std::cerr << "tetcheck: read " << std::chrono::duration<double>(read - start).count()
              << " s, checks " << std::chrono::duration<double>(done - read).count() << " s\n";
    for (const tetverify::CheckResult& r : results)
      std::cerr << "  " << r.name << " " << r.seconds << " s\n";
  }
  if (json)
    std::cout << tetverify::to_json(results, mesh.first_number);
  else
    std::cout << tetverify::to_text(results, mesh.first_number);
  if (!html_path.empty()) {
    tetreport::ReportInput report;
    report.mesh = &mesh;
    report.results = &results;
    report.mesh_name = base;
    report.files = files;
    report.input = !plc_path.empty()     ? "the PLC " + plc_path
                   : !input_path.empty() ? "the point set " + input_path
                                         : "the mesh's own points as the input point set";
    report.command_line = command_line(argc, argv);
    report.read_seconds = std::chrono::duration<double>(read - start).count();
    report.check_seconds = std::chrono::duration<double>(done - read).count();
    report.cut = cut;
    report.cut_axis_given = cut_axis_given;
    report.cut_position_given = cut_position_given;
    html_out << tetreport::html_report(report);
    html_out.close();
    if (timing)
      std::cerr << "tetcheck: html report "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - done).count()
                << " s\n";
    if (!html_out) {
      std::cerr << "tetcheck: cannot write the report " << html_path << "\n";
      return kExitUnreadable;
    }
  }
  return tetverify::all_passed(results) ? kExitPassed : kExitFailed;
}
