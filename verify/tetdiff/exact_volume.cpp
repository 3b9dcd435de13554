// The only CGAL translation unit of tetdiff. Mpzf (a binary floating-point number with an
// unbounded mantissa) holds differences and products of doubles exactly and, unlike Gmpq,
// never reduces fractions, so summing 10^5 determinants stays cheap.
#include "exact_volume.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Mpzf.h>

#include <algorithm>
#include <map>
#include <sstream>

namespace tetdiff {
namespace {

using Exact = CGAL::Mpzf;

// det(b - a, c - a, d - a) = 6 * signed volume of tet (a, b, c, d).
Exact six_volume(const tetmesh::MeshData& m, const int* c) {
  const double* a = &m.points[3 * c[0]];
  Exact u[3][3];
  for (int r = 0; r < 3; ++r) {
    const double* p = &m.points[3 * c[r + 1]];
    for (int k = 0; k < 3; ++k) u[r][k] = Exact(p[k]) - Exact(a[k]);
  }
  return u[0][0] * (u[1][1] * u[2][2] - u[1][2] * u[2][1]) -
         u[0][1] * (u[1][0] * u[2][2] - u[1][2] * u[2][0]) +
         u[0][2] * (u[1][0] * u[2][1] - u[1][1] * u[2][0]);
}

GroupVolume group(double key, long long tets, const Exact& six) {
  GroupVolume g;
  g.key = key;
  g.tets = tets;
  const CGAL::Gmpq q = static_cast<CGAL::Gmpq>(six);
  g.volume = CGAL::to_double(q / CGAL::Gmpq(6));
  std::ostringstream text;
  text << q;
  g.exact = text.str();
  return g;
}

}  // namespace

Volumes exact_volumes(const tetmesh::MeshData& m, const std::vector<double>& named) {
  Exact total(0.0), pool(0.0);
  long long pooled = 0;
  std::map<double, std::pair<long long, Exact>> by_key;
  const bool grouped = m.num_tet_attributes > 0 && m.tet_attributes.size() >= m.num_tets();
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    const Exact six = six_volume(m, &m.tets[t * m.corners_per_tet]);
    total += six;
    if (!grouped) continue;
    const double key = m.tet_attributes[t * m.num_tet_attributes];
    if (std::find(named.begin(), named.end(), key) == named.end()) {
      ++pooled;
      pool += six;
      continue;
    }
    auto& [count, sum] = by_key.try_emplace(key, 0, Exact(0.0)).first->second;
    ++count;
    sum += six;
  }
  Volumes v;
  v.total = group(0, static_cast<long long>(m.num_tets()), total);
  for (const auto& [key, entry] : by_key) v.groups.push_back(group(key, entry.first, entry.second));
  if (pooled > 0) {
    v.groups.push_back(group(0, pooled, pool));
    v.groups.back().pooled = true;
  }
  return v;
}

}  // namespace tetdiff
