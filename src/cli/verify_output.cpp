#include "cli/verify_output.h"

#ifdef TETMESH_HAVE_VERIFY
#include <string>
#include <vector>

#include "plc/nearly_planar.h"
#include "plc/plc.h"
#include "tetverify/verify_mesh.h"
#endif

namespace tetmesh::cli {

#ifdef TETMESH_HAVE_VERIFY

bool have_verifier() { return true; }

bool verify_output(const Options& o, const MeshData& in, const MeshData& out, std::ostream& report) {
  tetverify::VerifyRequest req;
  req.validity = true;
  const bool point_set = !o.plc && !o.refine;
  const bool refined = o.quality || o.fixed_volume || o.varying_volume || o.insert_points;
  // PLC checks apply when `in` has facets (-p): -C conformity, segments and face markers.
  req.plc_conformity = o.plc;
  req.merge_coplanar = !o.no_merge;  // -M: every input facet and edge on its own
  // -Y / -YY promise boundary faces and segments without Steiner points: -C checks it.
  if (o.plc) req.boundary_steiner = o.no_boundary_split;
  if (o.region_attributes > 0) {
    req.regions = true;
    req.region_attribute_mode = o.region_attributes;
  }
  if (o.check >= 2) {
    req.delaunay = point_set && !refined;
    // Refinement ends with flips that trade the constrained Delaunay property for quality.
    // So do -Y's interior Steiner points (cdt/suppress_steiner.h).
    req.cdt = o.plc && !refined && o.no_boundary_split == 0;
    if (o.quality) req.max_radius_edge = o.min_ratio;
    if (o.fixed_volume) req.max_volume = o.max_volume;
    req.size_bounds = o.varying_volume || !in.facet_constraints.empty() ||
                      !in.segment_constraints.empty();
  }
  // A facet planar only within -T is meshed as the triangles build_plc cut it into; the mesh
  // conforms to those exactly, so they are what is checked (tetcheck --plc --tolerance checks
  // against the input facets instead).
  const MeshData* plc_input = &in;
  MeshData cut_input;
  std::vector<int> cut;
  if (o.plc) {
    const plc::Plc plc = plc::build_plc(in, o);
    cut = plc::cut_facets(plc);
    if (!cut.empty()) {
      cut_input = plc::with_cut_facets(in, plc);
      plc_input = &cut_input;
    }
  }
  const auto results = tetverify::verify_mesh(out, plc_input, req);
  report << "Verifying the mesh with exact arithmetic (CGAL):\n";
  if (!cut.empty()) {
    std::string list;
    for (int f : cut) list += " " + std::to_string(f + in.first_number);
    report << "(planar only within -T, checked as the triangles they were cut into: facets" << list
           << "; their other triangles are facets " << in.facets.size() + in.first_number
           << " on)\n";
  }
  report << tetverify::to_text(results, o.zero_index ? 0 : out.first_number);
  return tetverify::all_passed(results);
}

#else

bool have_verifier() { return false; }

bool verify_output(const Options&, const MeshData&, const MeshData&, std::ostream& report) {
  report << "(built without verify/: only the library's self-check ran)\n";
  return true;
}

#endif

}  // namespace tetmesh::cli
