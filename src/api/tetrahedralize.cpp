// tetrahedralize(): validates the request and dispatches to the algorithm the switches select.
#include "tetmesh/tetrahedralize.h"

#include "cdt/detect_intersections.h"
#include "cdt/mesh_plc.h"
#include "delaunay/mesh_point_set.h"
#include "check/mesh_check.h"
#include "report/progress.h"
#include "report/quality_report.h"
#include "tetmesh/error.h"

namespace tetmesh {
namespace {

[[noreturn]] void not_implemented(const char* what) {
  throw Error(ErrorKind::NotImplemented, std::string(what) + " is not implemented yet");
}

// Switches that parse but whose features have not landed: refuse rather than ignore them.
void refuse_unimplemented(const Options& o) {
  if (o.refine) not_implemented("-r (reconstructing / refining a mesh)");
  if (o.quality) not_implemented("-q (quality mesh generation)");
  if (o.fixed_volume || o.varying_volume) not_implemented("-a (volume constraints)");
  if (o.region_attributes > 0 && !o.plc) not_implemented("-A without -p (region attributes)");
  if (o.insert_points && !o.plc) not_implemented("-i without -p (inserting additional points)");
  // -M keeps coplanar facets apart (plc/merge_coplanar.h); -S caps recovery's Steiner points.
}

// -C: the core's own exact consistency check (-CC adds local Delaunay; point sets only so far).
// A failure is a bug in tetmesh, reported as an internal error naming what broke.
void run_self_check(const Options& options, const MeshData& out, const LogSink& log) {
  // A PLC mesh is not Delaunay: its -CC check (constrained Delaunay) ran inside mesh_plc.
  const int level = options.plc ? 1 : options.check;
  const check::MeshCheckReport r = check::check_mesh(out, level);
  if (!r.passed()) {
    std::string message = "the mesh failed its consistency check:";
    for (const auto& p : r.problems) message += "\n  " + p;
    throw Error(ErrorKind::Internal, message);
  }
  if (log) {
    log("Checking consistency of the mesh: " + std::to_string(r.tets) + " tets, " +
        std::to_string(r.faces) + " faces, " + std::to_string(r.boundary_faces) +
        " boundary faces: ok.");
    if (level >= 2)
      log("Checking Delaunay property: " + std::to_string(r.checked_delaunay_faces) +
          " interior faces locally Delaunay: ok.");
  }
}

}  // namespace

MeshData tetrahedralize(std::string_view switches, const MeshData& in, const LogSink& log,
                        const ProgressCallback& progress) {
  return tetrahedralize(parse_switches(switches), in, log, progress);
}

MeshData tetrahedralize(const Options& options, const MeshData& in, const LogSink& log,
                        const ProgressCallback& callback) {
  refuse_unimplemented(options);
  const LogSink sink = options.quiet ? LogSink{} : log;
  // -d answers with the intersecting triangles and no mesh, so nothing below applies.
  if (options.detect_intersections) {
    if (!options.plc)
      throw Error(ErrorKind::Usage, "-d checks the facets of a PLC: use it with -p (-pd)");
    return cdt::detect_intersections(options, in, sink);
  }
  report::Progress progress(callback);
  MeshData out = options.plc ? cdt::mesh_plc(options, in, sink, progress)
                             : delaunay::mesh_point_set(options, in, sink, progress);
  if (options.check > 0) run_self_check(options, out, sink);
  if (options.verbose > 0 && sink) {
    sink("");
    for (const auto& line : report::quality_report_lines(report::quality_stats(out))) sink(line);
  }
  return out;
}

}  // namespace tetmesh
