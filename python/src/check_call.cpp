// _check(mesh fields, input fields or None, request) -> report dict: tetverify::verify_mesh on
// CGAL's exact kernels, GIL released. Without the verification layer (TETMESH_VERIFY=OFF) the
// call exists and raises, so the Python API is the same in every build.
#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "bindings.h"
#include "convert.h"
#include "tetmesh/error.h"
#ifdef TETMESH_HAVE_VERIFY
#include "tetverify/verify_mesh.h"
#endif

namespace tetmesh::python {
namespace {

#ifdef TETMESH_HAVE_VERIFY
// verify_mesh judges the mesh's structure but trusts what the readers check in files: finite
// coordinates, and input facets that refer to existing points. Arrays made in Python are
// checked here, so they raise an error instead of trapping (NaN in CGAL) or reading out of bounds.
void check_finite(const MeshData& m, const char* what) {
  for (std::size_t i = 0; i < m.points.size(); ++i)
    if (!std::isfinite(m.points[i]))
      throw Error(ErrorKind::Input, std::string("check: ") + what + " point " +
                                        std::to_string(i / 3) +
                                        " has a coordinate that is not a finite number");
}

void check_input(const MeshData& in) {
  check_finite(in, "input");
  const long long n = static_cast<long long>(in.num_points());
  for (std::size_t f = 0; f < in.facets.size(); ++f)
    for (std::size_t p = 0; p < in.facets[f].polygons.size(); ++p)
      for (int v : in.facets[f].polygons[p])
        if (v < 0 || v >= n)
          throw Error(ErrorKind::Input, "check input: facet " + std::to_string(f) + " polygon " +
                                            std::to_string(p) + " refers to point " +
                                            std::to_string(v) + "; the input has " +
                                            std::to_string(n) + " points (0-based)");
  if (!in.facet_markers.empty() && in.facet_markers.size() != in.facets.size())
    throw Error(ErrorKind::Input, "check input: facet_markers must be one per facet");
}

tetverify::VerifyRequest request_from(const py::dict& d) {
  tetverify::VerifyRequest r;
  for (const auto& [key, value] : d) {
    const std::string k = py::str(key);
    if (k == "validity")
      r.validity = value.cast<bool>();
    else if (k == "delaunay")
      r.delaunay = value.cast<bool>();
    else if (k == "plc_conformity")
      r.plc_conformity = value.cast<bool>();
    else if (k == "cdt")
      r.cdt = value.cast<bool>();
    else if (k == "regions")
      r.regions = value.cast<bool>();
    else if (k == "region_attribute_mode")
      r.region_attribute_mode = value.cast<int>();
    else if (k == "size_bounds")
      r.size_bounds = value.cast<bool>();
    else if (k == "boundary_steiner")
      r.boundary_steiner = value.cast<int>();
    else if (k == "steiner_ulps")
      r.steiner_ulps = value.cast<double>();
    else if (k == "tolerance")
      r.tolerance = value.cast<double>();
    else if (k == "merge_coplanar")
      r.merge_coplanar = value.cast<bool>();
    else if (k == "checks")
      r.checks = value.cast<std::vector<std::string>>();
    else if (k == "max_radius_edge")
      r.max_radius_edge = value.cast<double>();
    else if (k == "max_volume")
      r.max_volume = value.cast<double>();
    else if (k == "max_offenders")
      r.max_offenders = value.cast<std::size_t>();
    else
      throw py::type_error("check: unknown option '" + k + "'");
  }
  return r;
}

py::dict result_dict(const tetverify::CheckResult& r) {
  py::dict d;
  d["name"] = r.name;
  d["passed"] = r.passed;
  d["applicable"] = r.applicable;
  d["note"] = r.note;
  py::dict counts;
  for (const auto& [key, value] : r.counts) counts[py::str(key)] = value;
  d["counts"] = counts;
  d["failures"] = r.failures;
  py::list offenders;
  for (const auto& o : r.offenders) {
    py::dict od;
    od["kind"] = o.kind;
    od["id"] = o.id;
    od["vertices"] = o.vertices;
    od["coordinates"] = o.coordinates;
    od["what"] = o.what;
    offenders.append(od);
  }
  d["offenders"] = offenders;
  d["seconds"] = r.seconds;
  return d;
}
#endif

}  // namespace

void bind_check(py::module_& m) {
  m.def(
      "_check",
      [](const py::dict& mesh_fields, const py::object& input_fields, const py::dict& request) {
#ifdef TETMESH_HAVE_VERIFY
        const MeshData mesh = mesh_from_dict(mesh_fields);
        check_finite(mesh, "mesh");
        MeshData input;
        const bool has_input = !input_fields.is_none();
        if (has_input) {
          input = mesh_from_dict(input_fields.cast<py::dict>());
          check_input(input);
        }
        const tetverify::VerifyRequest req = request_from(request);
        std::vector<tetverify::CheckResult> results;
        {
          py::gil_scoped_release release;
          results = tetverify::verify_mesh(mesh, has_input ? &input : nullptr, req);
        }
        py::dict report;
        report["passed"] = tetverify::all_passed(results);
        py::list checks;
        for (const auto& r : results) checks.append(result_dict(r));
        report["checks"] = checks;
        return report;
#else
        (void)mesh_fields, (void)input_fields, (void)request;
        throw Error(ErrorKind::NotImplemented,
                    "tetmesh.check needs the verification layer (built with TETMESH_VERIFY=ON)");
#endif
      },
      py::arg("mesh"), py::arg("input"), py::arg("request"));
}

}  // namespace tetmesh::python
