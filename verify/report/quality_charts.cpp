#include "quality_charts.h"

#include <algorithm>
#include <cmath>

#include "number_text.h"
#include "report/quality_report.h"

namespace tetreport {
namespace {

// Index of the bin of v among lower bounds `lo` (ascending; the last bin is open-ended).
template <class Bins>
std::size_t bin_of(const Bins& lo, double v) {
  std::size_t i = lo.size() - 1;
  while (i > 0 && v < lo[i]) --i;
  return i;
}

template <class Bins>
std::vector<std::string> range_labels(const Bins& lo) {
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < lo.size(); ++i)
    labels.push_back(i + 1 < lo.size() ? short_number(lo[i]) + "-" + short_number(lo[i + 1])
                                       : ">= " + short_number(lo[i]));
  return labels;
}

}  // namespace

Histogram radius_edge_histogram(const TetMeasures& m) {
  const auto& bins = tetmesh::report::kRadiusEdgeBins;
  Histogram h;
  h.title = "Radius-edge ratio (circumradius / shortest edge)";
  h.x_label = "radius-edge ratio (regular tet: 0.612; tetmesh -q default bound: 2)";
  h.bin_labels = range_labels(bins);
  h.bin_labels.push_back("flat (inf)");
  h.bin_alert.assign(h.bin_labels.size(), 0);
  h.bin_alert.back() = 1;
  Histogram::Series s{"tets", "bar", std::vector<std::size_t>(h.bin_labels.size(), 0)};
  for (std::size_t t = 0; t < m.usable.size(); ++t) {
    if (!m.usable[t]) continue;
    const double q = m.radius_edge[t];
    ++s.counts[std::isfinite(q) ? bin_of(bins, q) : h.bin_labels.size() - 1];
  }
  h.series.push_back(std::move(s));
  return h;
}

Histogram dihedral_histogram(const TetMeasures& m) {
  const auto& bins = tetmesh::report::kDihedralBins;
  Histogram h;
  h.title = "Dihedral angles (degrees)";
  h.x_label = "dihedral angle in degrees (regular tet: 70.5)";
  h.bin_labels = range_labels(bins);
  h.bin_labels.back() = "175-180";
  Histogram::Series lo{"smallest of each tet", "bar", std::vector<std::size_t>(bins.size(), 0)};
  Histogram::Series hi{"largest of each tet", "bar2", std::vector<std::size_t>(bins.size(), 0)};
  for (std::size_t t = 0; t < m.usable.size(); ++t) {
    if (!m.usable[t] || !std::isfinite(m.min_dihedral[t])) continue;
    ++lo.counts[bin_of(bins, m.min_dihedral[t])];
    ++hi.counts[bin_of(bins, m.max_dihedral[t])];
  }
  h.series.push_back(std::move(lo));
  h.series.push_back(std::move(hi));
  return h;
}

Histogram volume_histogram(const TetMeasures& m) {
  Histogram h;
  h.title = "Tet volumes";
  h.x_label = "signed volume (log scale bins)";
  double lo = 0, hi = 0;
  bool any = false;
  for (std::size_t t = 0; t < m.usable.size(); ++t) {
    const double v = m.volume[t];
    if (!m.usable[t] || !(v > 0) || !std::isfinite(v)) continue;
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
  // Bin edges 10^(e0 + k * step): half decades for a narrow range, whole or several decades
  // for a wide one, at most 16 bins.
  std::vector<double> edges;
  if (any) {
    const double e0 = std::floor(std::log10(lo)), e1 = std::max(e0 + 1, std::ceil(std::log10(hi)));
    double step = e1 - e0 <= 4 ? 0.5 : std::ceil((e1 - e0) / 16);
    for (double e = e0; e < e1 + step / 2; e += step) edges.push_back(std::pow(10.0, e));
    if (edges.back() < hi) edges.push_back(hi);  // rounding of pow at the top edge
  }
  h.bin_labels.push_back("<= 0 (flat or inverted)");
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    h.bin_labels.push_back(short_number(edges[i]) + "-" + short_number(edges[i + 1]));
  h.bin_alert.assign(h.bin_labels.size(), 0);
  h.bin_alert[0] = 1;
  Histogram::Series s{"tets", "bar", std::vector<std::size_t>(h.bin_labels.size(), 0)};
  for (std::size_t t = 0; t < m.usable.size(); ++t) {
    const double v = m.volume[t];
    if (!m.usable[t] || std::isnan(v)) continue;
    if (!(v > 0)) {
      ++s.counts[0];
      continue;
    }
    std::size_t b = std::upper_bound(edges.begin(), edges.end(), v) - edges.begin();
    b = std::clamp<std::size_t>(b, 1, edges.size() - 1);  // v == hi falls in the last bin
    ++s.counts[b];
  }
  h.series.push_back(std::move(s));
  return h;
}

WorstTets worst_tets(const TetMeasures& m, double fraction) {
  WorstTets w;
  w.is_worst.assign(m.usable.size(), 0);
  std::vector<std::size_t> measured;
  for (std::size_t t = 0; t < m.usable.size(); ++t)
    if (m.usable[t] && !std::isnan(m.radius_edge[t])) measured.push_back(t);
  if (measured.empty()) return w;
  const std::size_t k = std::min(
      measured.size(),
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(fraction * measured.size()))));
  // Worst first; ties by tet index so the page is the same on every run.
  auto worse = [&](std::size_t a, std::size_t b) {
    return m.radius_edge[a] != m.radius_edge[b] ? m.radius_edge[a] > m.radius_edge[b] : a < b;
  };
  std::nth_element(measured.begin(), measured.begin() + (k - 1), measured.end(), worse);
  measured.resize(k);
  std::sort(measured.begin(), measured.end(), worse);
  for (std::size_t t : measured) w.is_worst[t] = 1;
  w.threshold = m.radius_edge[measured.back()];
  w.order = std::move(measured);
  return w;
}

}  // namespace tetreport
