#include "compare_meshes.h"

#include <algorithm>
#include <array>
#include <string>

#include "io/text_writer.h"

namespace tetdiff {
namespace {

using Point = std::array<double, 3>;

// An item keyed by the sorted coordinates of its corners (plus a marker when compared), with
// the id it has in its own mesh for the report.
template <std::size_t N>
struct Keyed {
  std::array<Point, N> corners;
  int marker = 0;
  long long id = -1;
  bool same_as(const Keyed& o) const { return corners == o.corners && marker == o.marker; }
  bool operator<(const Keyed& o) const {
    if (corners != o.corners) return corners < o.corners;
    return marker < o.marker;
  }
};

Point point(const tetmesh::MeshData& m, int v) {
  return {m.points[3 * v], m.points[3 * v + 1], m.points[3 * v + 2]};
}

// Shortest exact form, as the writers print it, so a report's numbers can be found in files.
std::string format_point(const Point& p) {
  return tetmesh::io::format_double(p[0]) + " " + tetmesh::io::format_double(p[1]) + " " +
         tetmesh::io::format_double(p[2]);
}

template <std::size_t N>
Keyed<N> keyed(const tetmesh::MeshData& m, const int* vertices, long long id, int marker) {
  Keyed<N> k;
  for (std::size_t i = 0; i < N; ++i) k.corners[i] = point(m, vertices[i]);
  std::sort(k.corners.begin(), k.corners.end());
  k.marker = marker;
  k.id = id;
  return k;
}

template <std::size_t N>
std::string describe(const std::string& kind, const Keyed<N>& k, const std::string& side,
                     const std::string& other, bool with_marker) {
  std::string s = kind;
  if (k.id >= 0) s += " " + std::to_string(k.id);
  s += " of " + side + " (";
  for (std::size_t i = 0; i < N; ++i) s += (i ? " | " : "") + format_point(k.corners[i]);
  s += ")";
  if (with_marker) s += " marker " + std::to_string(k.marker);
  return s + " not in " + other;
}

// Sorted-merge of two item lists; records a Difference when they are not equal as multisets.
// Ids shown are the file numbers (first_number added).
template <std::size_t N>
void compare_items(const std::string& what, const std::string& kind, std::vector<Keyed<N>> a,
                   std::vector<Keyed<N>> b, const SideMesh& sa, const SideMesh& sb,
                   bool with_marker, std::size_t max_items, Comparison& out) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  Difference d;
  d.what = what;
  std::vector<std::string> from_a, from_b;
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i] < b[j])) {
      if (from_a.size() < max_items) from_a.push_back(describe(kind, a[i], sa.name, sb.name, with_marker));
      ++d.only_a, ++i;
    } else if (i == a.size() || b[j] < a[i]) {
      if (from_b.size() < max_items) from_b.push_back(describe(kind, b[j], sb.name, sa.name, with_marker));
      ++d.only_b, ++j;
    } else {
      ++i, ++j;
    }
  }
  out.compared.push_back(what + " " + std::to_string(a.size()) + "/" + std::to_string(b.size()));
  if (d.only_a == 0 && d.only_b == 0) return;
  d.first = from_a;
  d.first.insert(d.first.end(), from_b.begin(), from_b.end());
  out.differences.push_back(std::move(d));
}

long long file_id(const tetmesh::MeshData& m, std::size_t i) {
  return static_cast<long long>(i) + m.first_number;
}

std::vector<Keyed<4>> tets_of(const tetmesh::MeshData& m) {
  std::vector<Keyed<4>> v;
  for (std::size_t t = 0; t < m.num_tets(); ++t)
    v.push_back(keyed<4>(m, &m.tets[t * m.corners_per_tet], file_id(m, t), 0));
  return v;
}

// Boundary faces of the tets (a face used by one tet), computed here rather than read from the
// .face file so the hull is compared whatever -f/-F asked for. Sorting beats a map by ~5x here.
std::vector<Keyed<3>> hull_faces_of(const tetmesh::MeshData& m) {
  std::vector<std::array<int, 3>> faces;
  faces.reserve(4 * m.num_tets());
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    const int* c = &m.tets[t * m.corners_per_tet];
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> face = {c[(f + 1) % 4], c[(f + 2) % 4], c[(f + 3) % 4]};
      std::sort(face.begin(), face.end());
      faces.push_back(face);
    }
  }
  std::sort(faces.begin(), faces.end());
  std::vector<Keyed<3>> v;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while (j < faces.size() && faces[j] == faces[i]) ++j;
    if (j - i == 1) v.push_back(keyed<3>(m, faces[i].data(), -1, 0));
    i = j;
  }
  return v;
}

// Distinct coordinates of the tet corners, or of the hull-face corners.
std::vector<Keyed<1>> vertex_set(const tetmesh::MeshData& m, bool boundary_only) {
  std::vector<Keyed<1>> v;
  if (boundary_only) {
    for (const Keyed<3>& f : hull_faces_of(m))
      for (const Point& p : f.corners) v.push_back({{p}, 0, -1});
  } else {
    for (std::size_t i = 0; i < m.num_tets() * m.corners_per_tet; ++i)
      if (i % m.corners_per_tet < 4) v.push_back({{point(m, m.tets[i])}, 0, -1});
  }
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), [](const Keyed<1>& x, const Keyed<1>& y) { return x.same_as(y); }),
          v.end());
  return v;
}

// Every output point, repeats kept: -J keeps unused and duplicate points, -o2 adds mid-edge nodes.
std::vector<Keyed<1>> all_points(const tetmesh::MeshData& m) {
  std::vector<Keyed<1>> v;
  for (std::size_t p = 0; p < m.num_points(); ++p) v.push_back({{point(m, static_cast<int>(p))}, 0, file_id(m, p)});
  return v;
}

template <std::size_t N>
std::vector<Keyed<N>> listed_items(const tetmesh::MeshData& m, const std::vector<int>& ids,
                                   const std::vector<int>& markers) {
  std::vector<Keyed<N>> v;
  for (std::size_t i = 0; i < ids.size() / N; ++i)
    v.push_back(keyed<N>(m, &ids[N * i], file_id(m, i), markers.empty() ? 0 : markers[i]));
  return v;
}

}  // namespace

Comparison compare_point_set_meshes(const SideMesh& a, const SideMesh& b, std::size_t max_items) {
  Comparison out;
  const tetmesh::MeshData& ma = *a.mesh;
  const tetmesh::MeshData& mb = *b.mesh;
  compare_items<1>("vertices", "vertex", vertex_set(ma, false), vertex_set(mb, false), a, b, false,
                   max_items, out);
  const bool general = a.general_position && b.general_position;
  if (a.hull_coplanar || b.hull_coplanar) {
    // Coplanar hull points: the hull's triangulation is not unique, its vertices are.
    compare_items<1>("hull vertices", "hull vertex", vertex_set(ma, true), vertex_set(mb, true), a,
                     b, false, max_items, out);
    out.skipped.push_back("hull faces: coplanar hull points, the triangulation is not unique");
  } else {
    compare_items<3>("hull faces", "hull face", hull_faces_of(ma), hull_faces_of(mb), a, b, false,
                     max_items, out);
  }
  if (!general) {
    out.skipped.push_back("tets: points not in general position, the Delaunay tetrahedralization "
                          "is not unique (tets " + std::to_string(ma.num_tets()) + "/" +
                          std::to_string(mb.num_tets()) + ")");
  } else {
    compare_items<4>("tets", "tet", tets_of(ma), tets_of(mb), a, b, false, max_items, out);
  }
  if (general || ma.corners_per_tet == 4)
    compare_items<1>("points", "point", all_points(ma), all_points(mb), a, b, false, max_items, out);
  else
    out.skipped.push_back("points: -o2 mid-edge nodes depend on the (non-unique) edges");
  // Listed faces and edges carry boundary markers: compared with them when both wrote them.
  const bool face_markers = !ma.triface_markers.empty() && !mb.triface_markers.empty();
  const bool edge_markers = !ma.edge_markers.empty() && !mb.edge_markers.empty();
  if (general && !ma.trifaces.empty() && !mb.trifaces.empty())
    compare_items<3>(".face faces", "face", listed_items<3>(ma, ma.trifaces, face_markers ? ma.triface_markers : std::vector<int>{}),
                     listed_items<3>(mb, mb.trifaces, face_markers ? mb.triface_markers : std::vector<int>{}), a, b,
                     face_markers, max_items, out);
  else if (!ma.trifaces.empty() || !mb.trifaces.empty())
    out.skipped.push_back(".face: " + std::string(general ? "written by one side only" : "not unique"));
  if (general && !ma.edges.empty() && !mb.edges.empty())
    compare_items<2>(".edge edges", "edge", listed_items<2>(ma, ma.edges, edge_markers ? ma.edge_markers : std::vector<int>{}),
                     listed_items<2>(mb, mb.edges, edge_markers ? mb.edge_markers : std::vector<int>{}), a, b,
                     edge_markers, max_items, out);
  else if (!ma.edges.empty() || !mb.edges.empty())
    out.skipped.push_back(".edge: " + std::string(general ? "written by one side only" : "not unique"));
  return out;
}

}  // namespace tetdiff
