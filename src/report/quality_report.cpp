#include "report/quality_report.h"

#include "report/tet_quality.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "io/c_number.h"

namespace tetmesh::report {

const std::array<double, 12> kRadiusEdgeBins = {0,   0.707, 1,   1.1, 1.2, 1.4,
                                                1.6, 1.8,   2.0, 2.5, 3,   10};
const std::array<double, 16> kAspectRatioBins = {1.1547, 1.5, 2,   2.5,  3,    4,     6,      10,
                                                 15,     25,  50,  100,  300,  1000,  10000, 100000};
const std::array<double, 18> kDihedralBins = {0,  5,  10,  30,  40,  50,  60,  70,  80,
                                              90, 100, 110, 120, 130, 140, 150, 170, 175};

namespace {

template <std::size_t N>
void count_in(std::array<std::size_t, N>& hist, const std::array<double, N>& bins, double v) {
  std::size_t i = N - 1;
  while (i > 0 && v < bins[i]) --i;
  ++hist[i];
}

}  // namespace

QualityStats quality_stats(const MeshData& mesh) {
  QualityStats s;
  const std::size_t n = mesh.num_tets();
  s.tets = n;
  if (n == 0) return s;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  s.min_volume = s.min_edge = s.min_dihedral = kInf;
  s.max_volume = s.max_edge = s.max_dihedral = -kInf;
  for (std::size_t t = 0; t < n; ++t) {
    const TetQuality q = tet_quality(mesh, t);
    s.min_volume = std::min(s.min_volume, q.volume);
    s.max_volume = std::max(s.max_volume, q.volume);
    s.min_edge = std::min(s.min_edge, q.shortest_edge);
    s.max_edge = std::max(s.max_edge, q.longest_edge);
    s.min_dihedral = std::min(s.min_dihedral, q.min_dihedral);
    s.max_dihedral = std::max(s.max_dihedral, q.max_dihedral);
    for (double angle : q.dihedrals) count_in(s.dihedral_histogram, kDihedralBins, angle);
    count_in(s.radius_edge_histogram, kRadiusEdgeBins, q.radius_edge_ratio);
    count_in(s.aspect_ratio_histogram, kAspectRatioBins, q.aspect_ratio);
  }
  return s;
}

namespace {

// "%g" in the C locale, whatever the program's locale (io/c_number.h).
std::string g(double x, int width = 0) { return io::c_number(x, 'g', 6, width); }

// Label of bin i: "< hi" for a first bin starting at 0 (unless `closed_top`, the dihedral
// case, where bins read "lo - hi" up to 180), "lo - hi" in the middle, "lo -" for an open top.
template <std::size_t N>
std::string bin_label(const std::array<double, N>& bins, std::size_t i, bool closed_top) {
  const bool last = i + 1 == N;
  if (last && closed_top) return g(bins[i]) + " - 180";
  if (last) return g(bins[i]) + " -";
  if (bins[i] == 0 && !closed_top) return "< " + g(bins[i + 1]);
  return g(bins[i]) + " - " + g(bins[i + 1]);
}

// Two columns, as TetGen prints its histograms.
template <std::size_t N>
void histogram(std::vector<std::string>& out, const std::array<std::size_t, N>& h,
               const std::array<double, N>& bins, bool closed_top, const char* unit) {
  const std::size_t half = (N + 1) / 2;
  for (std::size_t r = 0; r < half; ++r) {
    std::string line;
    for (std::size_t col = 0; col < 2; ++col) {
      std::size_t i = r + col * half;
      if (i >= N) continue;
      char cell[96];
      std::snprintf(cell, sizeof cell, "  %16s%s: %8zu", bin_label(bins, i, closed_top).c_str(),
                    unit, h[i]);
      line += cell;
    }
    out.push_back(line);
  }
}

}  // namespace

std::vector<std::string> quality_report_lines(const QualityStats& s) {
  std::vector<std::string> out;
  out.push_back("Mesh quality statistics:");
  out.push_back("");
  if (s.tets == 0) {
    out.push_back("  (no tetrahedra)");
    return out;
  }
  out.push_back("  Smallest volume: " + g(s.min_volume, 14) + "   |  Largest volume: " +
                g(s.max_volume, 14));
  out.push_back("  Shortest edge:   " + g(s.min_edge, 14) + "   |  Longest edge:   " +
                g(s.max_edge, 14));
  out.push_back("  Smallest dihedral: " + g(s.min_dihedral, 12) + "   |  Largest dihedral: " +
                g(s.max_dihedral, 12));
  out.push_back("");
  out.push_back("  Radius-edge ratio histogram:");
  histogram(out, s.radius_edge_histogram, kRadiusEdgeBins, false, "");
  out.push_back("  (A tetrahedron's radius-edge ratio is its radius of circumsphere divided by its");
  out.push_back("   shortest edge length)");
  out.push_back("");
  out.push_back("  Aspect ratio histogram:");
  histogram(out, s.aspect_ratio_histogram, kAspectRatioBins, false, "");
  out.push_back("  (A tetrahedron's aspect ratio is its longest edge length divided by the");
  out.push_back("   diameter of its inscribed sphere)");
  out.push_back("");
  out.push_back("  Dihedral angle histogram:");
  histogram(out, s.dihedral_histogram, kDihedralBins, true, " degrees");
  out.push_back("");
  return out;
}

}  // namespace tetmesh::report
