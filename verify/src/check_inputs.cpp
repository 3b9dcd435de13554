// Before any check runs: CGAL's exact kernels cannot take a NaN or an infinity, and the PLC
// checks index the input's points blindly, so both are screened here first.
#include <cmath>
#include <string>

#include "checks.h"
#include "tetmesh/error.h"

namespace tetverify {

CheckResult check_finite_points(const tetmesh::MeshData& mesh, std::size_t max_offenders) {
  CheckResult r;
  r.name = "coordinates";
  const std::size_t n = mesh.points.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = &mesh.points[3 * i];
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
    r.passed = false;
    ++r.failures;
    if (r.offenders.size() < max_offenders)
      r.offenders.push_back({"point", static_cast<long long>(i), {static_cast<long long>(i)},
                             {p[0], p[1], p[2]}, "a coordinate is not a finite number"});
  }
  r.counts = {{"points", static_cast<long long>(n)},
              {"not_finite", static_cast<long long>(r.failures)}};
  if (!r.passed) r.note = "no other check can run on points that are not finite numbers";
  return r;
}

void check_input_plc(const tetmesh::MeshData& input) {
  auto fail = [](const std::string& what) {
    throw tetmesh::Error(tetmesh::ErrorKind::Input, "verification input: " + what);
  };
  const long long n = static_cast<long long>(input.points.size() / 3);
  for (std::size_t i = 0; i < input.points.size(); ++i)
    if (!std::isfinite(input.points[i]))
      fail("point " + std::to_string(i / 3) + " has a coordinate that is not a finite number");
  for (std::size_t f = 0; f < input.facets.size(); ++f) {
    const tetmesh::Facet& facet = input.facets[f];
    for (std::size_t q = 0; q < facet.polygons.size(); ++q)
      for (int v : facet.polygons[q])
        if (v < 0 || v >= n)
          fail("facet " + std::to_string(f) + " polygon " + std::to_string(q) +
               " refers to point " + std::to_string(v) + "; only " + std::to_string(n) +
               " points exist");
    for (double c : facet.holes)
      if (!std::isfinite(c)) fail("facet " + std::to_string(f) + " has a hole point that is not finite");
  }
  for (double c : input.holes)
    if (!std::isfinite(c)) fail("a hole point has a coordinate that is not a finite number");
  for (std::size_t i = 0; i + 4 < input.regions.size(); i += 5)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(input.regions[i + static_cast<std::size_t>(k)]))
        fail("region " + std::to_string(i / 5) + " has a coordinate that is not a finite number");
  if (!input.facet_markers.empty() && input.facet_markers.size() != input.facets.size())
    fail(std::to_string(input.facet_markers.size()) + " facet markers for " +
         std::to_string(input.facets.size()) + " facets");
}

}  // namespace tetverify
