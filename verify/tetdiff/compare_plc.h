// Compares two meshes of the same PLC (-p) by the domain they fill, not by their tets: total
// and per-region volume (exact when neither side added Steiner points, else to kRelative), the
// number of regions, empty holes, and the boundary markers with the area each one covers.
#pragma once

#include <cstddef>

#include "compare_meshes.h"
#include "plc_measures.h"

namespace tetdiff {

// Volumes and areas of Steiner meshes are sums of rounded values: agreement to this relative
// difference. Observed differences on the corpus are about 1e-15 (docs/cross-check.md).
constexpr double kRelative = 1e-12;

// `region_attributes`: the run has -A or -AA. Without it an attribute column is no region
// attribute (tetgen 1.5 carries a Medit input's Tetrahedra refs through -p as a column of
// zeros), so region volumes are not compared.
Comparison compare_plc_meshes(const SideMesh& a, const PlcMeasures& ma, const SideMesh& b,
                              const PlcMeasures& mb, bool region_attributes, std::size_t max_items);

}  // namespace tetdiff
