#include "culprit_tets.h"

#include <algorithm>

#include "tet_measures.h"

namespace tetreport {
namespace {

// A tet matches an offender given by vertices when it contains all of them (up to 4
// vertices) or when all its corners are among them (more than 4: a face with its apexes).
struct Wanted {
  std::vector<long long> vertices;
  std::size_t order;  // position of the offender in the reports, for Culprits::first
};

bool matches(const int* corners, const Wanted& w) {
  auto has = [&](long long v) { return std::find(corners, corners + 4, v) != corners + 4; };
  if (w.vertices.size() <= 4) return std::all_of(w.vertices.begin(), w.vertices.end(), has);
  return std::all_of(corners, corners + 4, [&](int c) {
    return std::find(w.vertices.begin(), w.vertices.end(), c) != w.vertices.end();
  });
}

}  // namespace

Culprits culprit_tets(const tetmesh::MeshData& mesh,
                      const std::vector<tetverify::CheckResult>& results) {
  const std::size_t n = mesh.num_tets();
  Culprits c;
  c.is_culprit.assign(n, 0);
  std::vector<Wanted> wanted;
  std::vector<char> wanted_vertex(mesh.num_points(), 0);
  std::size_t order = 0, first_order = static_cast<std::size_t>(-1);
  for (const tetverify::CheckResult& r : results) {
    if (!r.applicable || r.passed) continue;
    for (const tetverify::Offender& o : r.offenders) {
      ++order;
      if (o.kind == "tet") {
        if (o.id >= 0 && static_cast<std::size_t>(o.id) < n && tet_is_usable(mesh, o.id)) {
          c.is_culprit[o.id] = 1;
          if (order < first_order) first_order = order, c.first = o.id;
        }
      } else if ((o.kind == "face" || o.kind == "edge" || o.kind == "point") &&
                 !o.vertices.empty()) {
        bool in_range = true;
        for (long long v : o.vertices)
          in_range = in_range && v >= 0 && static_cast<std::size_t>(v) < mesh.num_points();
        if (!in_range) continue;
        wanted.push_back({o.vertices, order});
        for (long long v : o.vertices) wanted_vertex[v] = 1;
      }
    }
  }
  if (!wanted.empty())
    for (std::size_t t = 0; t < n; ++t) {
      if (!tet_is_usable(mesh, t)) continue;
      const int* corners = &mesh.tets[t * mesh.corners_per_tet];
      if (!std::any_of(corners, corners + 4, [&](int v) { return wanted_vertex[v]; })) continue;
      for (const Wanted& w : wanted)
        if (matches(corners, w)) {
          c.is_culprit[t] = 1;
          if (w.order < first_order) first_order = w.order, c.first = static_cast<long long>(t);
        }
    }
  c.count = static_cast<std::size_t>(std::count(c.is_culprit.begin(), c.is_culprit.end(), 1));
  return c;
}

}  // namespace tetreport
