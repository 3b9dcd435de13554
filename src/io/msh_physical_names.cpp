// $PhysicalNames: "count", then per name "dimension tag \"name\"". tetmesh's -GG output names
// its groups "marker <m>" and "region <a>" (docs/formats-vtk-gmsh.md) because gmsh's physical
// tags must be positive whole numbers and markers or attributes need not be; those values
// come back here. Any other name (gmsh's own, a user's) is left alone.
#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include "io/msh_sections.h"

namespace tetmesh::io {
namespace {

// The number after `prefix` when `name` is exactly prefix + number.
bool named_number(std::string_view name, std::string_view prefix, bool integer, double& value) {
  if (name.substr(0, prefix.size()) != prefix) return false;
  std::string_view number = name.substr(prefix.size());
  const char* end = number.data() + number.size();
  if (integer) {
    int v = 0;
    auto [p, ec] = std::from_chars(number.data(), end, v);
    if (ec != std::errc() || p != end || number.empty()) return false;
    value = v;
    return true;
  }
  double v = 0;
  auto [p, ec] = std::from_chars(number.data(), end, v);
  if (ec != std::errc() || p != end || number.empty() || !std::isfinite(v)) return false;
  value = v;
  return true;
}

}  // namespace

void read_msh_physical_names(MshCursor& c, MshNamedValues& names) {
  std::uint64_t n = c.text_count("number of physical names");
  for (std::uint64_t i = 0; i < n; ++i) {
    std::uint64_t dim = c.text_count("physical group dimension");
    std::uint64_t tag = c.text_count("physical tag");
    std::string_view name = c.quoted_text("physical name");
    double value = 0;
    if (tag > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) continue;
    if ((dim == 2 && named_number(name, "marker ", true, value)) ||
        (dim == 3 && named_number(name, "region ", false, value)))
      names[{static_cast<int>(dim), static_cast<int>(tag)}] = value;
  }
}

}  // namespace tetmesh::io
