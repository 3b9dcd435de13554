#include "cross_check.h"

#include <cctype>
#include <exception>
#include <filesystem>

#include "cli/file_naming.h"
#include "cli/read_input.h"
#include "compare_plc.h"
#include "side_run.h"
#include "switch_map.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"
#include "tetmesh/options.h"
#include "tetverify/verify_mesh.h"

namespace tetdiff {
namespace {

// tetmesh's exit codes (include/tetmesh/error.h), so a failure says which kind of error it was.
std::string tetmesh_exit_meaning(int code) {
  switch (code) {
    case 1: return "usage";
    case 2: return "io";
    case 3: return "input";
    case 4: return "infeasible";
    case 5: return "not implemented";
    case 6: return "verification failed";
    case 70: return "internal";
    default: return "unknown";
  }
}

struct Verified {
  std::vector<tetverify::CheckResult> results;
  bool general_position = false;
  bool hull_coplanar = false;
  long long holes_filled = -1;  // hole points inside tets; -1: the holes check did not run
};

// `merges`: the side may merge coplanar facets (tetmesh -p without -M; tetgen always gets -M).
Verified verify_side(const SideRun& run, const tetmesh::MeshData& input, const tetmesh::Options& o,
                     bool point_set, bool merges, std::size_t max_items, SideSummary& s) {
  Verified v;
  tetverify::VerifyRequest req;
  req.delaunay = point_set;
  // PLCs as tetmesh -C checks them; -CC adds the CDT property (not after -q's flips).
  req.regions = !point_set;
  req.region_attribute_mode = o.region_attributes;
  req.cdt = !point_set && o.check >= 2 && !o.quality;
  req.merge_coplanar = merges;
  if (o.quality) req.max_radius_edge = o.min_ratio;
  if (o.fixed_volume) req.max_volume = o.max_volume;
  req.max_offenders = max_items;
  v.results = tetverify::verify_mesh(run.mesh, &input, req);
  s.verified = tetverify::all_passed(v.results);
  for (const tetverify::CheckResult& r : v.results) {
    if (r.applicable && !r.passed) {
      s.failed_checks.push_back(r.name);
      s.problems.push_back(tetverify::to_text(r, run.mesh.first_number));
    }
  }
  const tetverify::CheckResult* identity = tetverify::find_check(v.results, "cgal_identity");
  v.general_position = identity && identity->applicable;
  const tetverify::CheckResult* hull = tetverify::find_check(v.results, "convex_hull");
  v.hull_coplanar = hull && hull->count("coplanar_edges") > 0;
  const tetverify::CheckResult* holes = tetverify::find_check(v.results, "holes");
  if (holes && holes->applicable) v.holes_filled = holes->count("holes_with_tets");
  return v;
}

bool indices_ok(const Verified& v) {
  const tetverify::CheckResult* r = tetverify::find_check(v.results, "indices");
  return !r || r->passed;
}

SideSummary summarize(const SideRun& run, bool is_tetmesh) {
  SideSummary s;
  s.name = run.name;
  s.process = describe(run.process);
  s.exit_code = run.process.exited ? run.process.exit_code : -1;
  s.seconds = run.process.seconds;
  s.peak_kib = run.process.peak_kib;
  s.ran_ok = run.have_mesh;
  if (run.have_mesh) {
    s.points = static_cast<long long>(run.mesh.num_points());
    s.tets = static_cast<long long>(run.mesh.num_tets());
  } else if (!run.read_error.empty()) {
    s.problems.push_back("its output cannot be read: " + run.read_error);
  } else {
    std::string p = s.process;
    if (is_tetmesh && run.process.exited) p += " (" + tetmesh_exit_meaning(s.exit_code) + ")";
    if (!run.stderr_tail.empty()) p += ": " + run.stderr_tail;
    s.problems.push_back(p);
  }
  return s;
}

// tetgen reads no gmsh .msh: it gets what tetmesh read from it, written as a TetGen file (the
// PLC as .smesh with -p, else the points as .node) in the scratch folder. "" for other inputs.
std::string tetgen_copy_of_msh(const std::string& input, const tetmesh::MeshData& in,
                               const tetmesh::Options& options, const std::string& scratch) {
  std::filesystem::path path(input);
  std::string ext = path.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != ".msh") return "";
  std::filesystem::create_directories(scratch + "/tetgen-input");
  tetmesh::io::WriteOptions w;
  w.first_number = 1;
  std::string out = scratch + "/tetgen-input/" + path.stem().string();
  if (options.plc) {
    tetmesh::MeshData plc;
    plc.points = in.points;
    plc.facets = in.facets;
    plc.facet_markers = in.facet_markers;
    tetmesh::io::write_smesh(out + ".smesh", plc, w);
    return out + ".smesh";
  }
  tetmesh::io::write_node(out + ".node", in, w);
  return out + ".node";
}

}  // namespace

const char* to_string(Status s) {
  switch (s) {
    case Status::Agree: return "agree";
    case Status::Differ: return "DIFFER";
    case Status::VerifyFailed: return "VERIFY-FAILED";
    case Status::NotImplemented: return "NOT-IMPLEMENTED";
    case Status::TetmeshFailed: return "TETMESH-FAILED";
    case Status::TetgenFailed: return "TETGEN-FAILED";
    case Status::Unreadable: return "UNREADABLE";
  }
  return "?";
}

Row cross_check(const std::string& input, const std::string& switches, const CrossCheckConfig& c) {
  Row row;
  row.input = input;
  row.switches = switches.empty() ? "-" : switches;
  const MappedSwitches mapped = map_switches(switches);
  row.notes = mapped.notes;
  const tetmesh::Options options = tetmesh::parse_switches(mapped.tetmesh);
  row.tetmesh.name = "tetmesh";
  row.tetgen.name = "tetgen";

  tetmesh::MeshData in;
  try {
    in = tetmesh::cli::read_input(tetmesh::cli::resolve_files(input, options), options);
  } catch (const std::exception& e) {
    row.status = Status::Unreadable;
    row.input_error = e.what();
    return row;
  }
  row.input_points = static_cast<long long>(in.num_points());
  const bool point_set = !options.plc && !options.refine;

  SideRun ours = run_side("tetmesh", c.tetmesh_program, mapped.tetmesh, input, c.scratch + "/tetmesh",
                          c.timeout_seconds);
  std::string tetgen_input = tetgen_copy_of_msh(input, in, options, c.scratch);
  if (!tetgen_input.empty())
    row.notes.push_back("tetgen reads no .msh: it meshed tetmesh's reading of it, as " +
                        std::filesystem::path(tetgen_input).filename().string());
  else
    tetgen_input = input;
  SideRun ref = run_side("tetgen", c.tetgen_program, mapped.tetgen, tetgen_input, c.scratch + "/tetgen",
                         c.timeout_seconds);
  row.tetmesh = summarize(ours, true);
  row.tetgen = summarize(ref, false);

  Verified vo, vr;
  const bool tetmesh_merges = !options.no_merge;
  if (ours.have_mesh)
    vo = verify_side(ours, in, options, point_set, tetmesh_merges, c.max_items, row.tetmesh);
  if (ref.have_mesh) vr = verify_side(ref, in, options, point_set, false, c.max_items, row.tetgen);

  if (ours.have_mesh && ref.have_mesh) {
    // Degeneracy is a property of the input; a side whose mesh is broken cannot judge it.
    bool general = vo.general_position && vr.general_position;
    if (row.tetmesh.verified != row.tetgen.verified)
      general = row.tetmesh.verified ? vo.general_position : vr.general_position;
    SideMesh a{"tetmesh", &ours.mesh, general, vo.hull_coplanar || vr.hull_coplanar};
    SideMesh b{"tetgen", &ref.mesh, general, vo.hull_coplanar || vr.hull_coplanar};
    if (point_set) {
      row.comparison = compare_point_set_meshes(a, b, c.max_items);
    } else {
      // Indices must be valid to measure; a side failing them is blamed by its verifier.
      const bool measurable = indices_ok(vo) && indices_ok(vr);
      if (measurable) {
        PlcMeasures mo = measure_plc_mesh(ours.mesh, in, !options.all_faces);
        PlcMeasures mr = measure_plc_mesh(ref.mesh, in, !options.all_faces);
        mo.holes_filled = vo.holes_filled;
        mr.holes_filled = vr.holes_filled;
        row.tetmesh.steiner_points = mo.steiner_points;
        row.tetgen.steiner_points = mr.steiner_points;
        row.comparison = compare_plc_meshes(a, mo, b, mr, options.region_attributes > 0, c.max_items);
      } else {
        row.comparison.skipped.push_back("PLC measures: a side's mesh has invalid indices");
      }
    }
  }

  if (!ours.have_mesh)
    row.status = ours.process.exited && ours.process.exit_code == tetmesh::exit_code(tetmesh::ErrorKind::NotImplemented)
                     ? Status::NotImplemented
                     : Status::TetmeshFailed;
  else if (!ref.have_mesh)
    row.status = Status::TetgenFailed;
  else if (!row.tetmesh.verified || !row.tetgen.verified)
    row.status = Status::VerifyFailed;
  else if (!row.comparison.differences.empty())
    row.status = Status::Differ;
  else
    row.status = Status::Agree;
  return row;
}

}  // namespace tetdiff
