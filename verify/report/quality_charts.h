// The report's quality section: histograms of radius-edge ratio, dihedral angles and tet
// volume, and the worst-shaped tets (largest radius-edge ratio).
#pragma once

#include <cstddef>
#include <vector>

#include "svg_histogram.h"
#include "tet_measures.h"

namespace tetreport {

// The same radius-edge and dihedral bins as tetmesh -V (src/report/quality_report.h), plus a
// "flat" bin for tets of zero volume. Volumes get decade (or half-decade) bins over the range
// present and an alert bin for volume <= 0.
Histogram radius_edge_histogram(const TetMeasures& m);
Histogram dihedral_histogram(const TetMeasures& m);
Histogram volume_histogram(const TetMeasures& m);

// The ceil(fraction * measured tets) tets with the largest radius-edge ratio (at least one
// when any tet is measured), as a flag per tet, and the same tets sorted worst first.
struct WorstTets {
  std::vector<char> is_worst;
  std::vector<std::size_t> order;  // worst first
  double threshold = 0;            // the smallest ratio among them
};
WorstTets worst_tets(const TetMeasures& m, double fraction);

}  // namespace tetreport
