// Medit .mesh (manual 4.2.4), ascii: "keyword count item..." sections in any order, free
// format (tokens may wrap lines), 1-based indices, every item ending with an integer ref.
// We keep Vertices (ref -> point marker), Edges, Triangles and Quadrilaterals (facets, ref ->
// facet marker) and Tetrahedra (ref -> tet attribute); other sections of known item size are
// stepped over, and an unknown one stops the reader since its size cannot be known.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "io/surface_polygon.h"
#include "io/text_reader.h"
#include "io/text_writer.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"

namespace tetmesh::io {
namespace {

bool keyword_is(std::string_view token, std::string_view keyword) {
  if (token.size() != keyword.size()) return false;
  for (std::size_t i = 0; i < token.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(token[i])) !=
        std::tolower(static_cast<unsigned char>(keyword[i])))
      return false;
  return true;
}

// Sections we do not use, with the number of tokens per item in 3D (libMeshb's table).
struct SkippedSection {
  const char* name;
  int tokens;
};
constexpr SkippedSection kSkipped[] = {{"Corners", 1},
                                       {"RequiredVertices", 1},
                                       {"Ridges", 1},
                                       {"RequiredEdges", 1},
                                       {"RequiredTriangles", 1},
                                       {"RequiredQuadrilaterals", 1},
                                       {"RequiredTetrahedra", 1},
                                       {"Normals", 3},
                                       {"Tangents", 3},
                                       {"NormalAtVertices", 2},
                                       {"TangentAtVertices", 2},
                                       {"NormalAtTriangleVertices", 3},
                                       {"NormalAtQuadrilateralVertices", 3},
                                       {"TangentAtEdges", 3},
                                       {"Hexahedra", 9},
                                       {"Prisms", 7},
                                       {"Pyramids", 6}};

// Items of one element section, 1-based corners as read plus the line each started on.
struct Items {
  int corners = 0;
  std::vector<long long> vertex;
  std::vector<int> ref;
  std::vector<int> line;
};

int take_count(TextReader& r, const std::string& section) {
  int n = r.take_int_continued("item count");
  if (n < 0) r.fail(section + " count " + std::to_string(n) + " is negative");
  return n;
}

// Reads `n` items of `corners` vertex indices and a ref each.
void read_items(TextReader& r, int n, Items& items) {
  std::size_t k = static_cast<std::size_t>(items.corners) + 1;
  std::size_t reservable = std::min<std::size_t>(n, r.remaining_bytes() / (2 * k));
  items.vertex.reserve(items.vertex.size() + reservable * items.corners);
  items.ref.reserve(items.ref.size() + reservable);
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < items.corners; ++c) {
      items.vertex.push_back(r.take_int_continued("vertex index"));
      if (c == 0) items.line.push_back(r.line());
    }
    items.ref.push_back(r.take_int_continued("reference number"));
  }
}

std::string at(const std::string& name, int line) { return name + ":" + std::to_string(line); }

}  // namespace

void parse_medit(std::string_view text, const std::string& name, MeshData& m) {
  TextReader r(text, name);
  int dimension = 0;
  bool have_vertices = false;
  std::vector<double> points;
  std::vector<int> point_refs;
  Items edges, triangles, quads, tets;
  edges.corners = 2;
  triangles.corners = 3;
  quads.corners = 4;
  tets.corners = 4;
  bool have_tets = false;

  if (r.at_end()) r.fail("empty file; expected 'MeshVersionFormatted'");
  while (!r.at_end()) {
    std::string_view kw = r.take_continued("section keyword");
    std::string section(kw.substr(0, 40));
    if (keyword_is(kw, "End")) break;
    if (keyword_is(kw, "MeshVersionFormatted")) {
      int version = r.take_int_continued("mesh version");
      if (version < 1 || version > 4)
        r.fail("unknown MeshVersionFormatted " + std::to_string(version));
    } else if (keyword_is(kw, "Dimension")) {
      dimension = r.take_int_continued("dimension");
      if (dimension != 3)
        r.fail("only 3-dimensional meshes are supported (Dimension " + std::to_string(dimension) +
               ")");
    } else if (keyword_is(kw, "Vertices")) {
      if (dimension != 3) r.fail("Vertices section before 'Dimension 3'");
      if (have_vertices) r.fail("second Vertices section");
      have_vertices = true;
      int n = take_count(r, section);
      std::size_t reservable = std::min<std::size_t>(n, r.remaining_bytes() / 8);
      points.reserve(3 * reservable);
      point_refs.reserve(reservable);
      for (int i = 0; i < n; ++i) {
        points.push_back(r.take_double_continued("vertex x coordinate"));
        points.push_back(r.take_double_continued("vertex y coordinate"));
        points.push_back(r.take_double_continued("vertex z coordinate"));
        point_refs.push_back(r.take_int_continued("vertex reference number"));
      }
    } else if (keyword_is(kw, "Edges")) {
      read_items(r, take_count(r, section), edges);
    } else if (keyword_is(kw, "Triangles")) {
      read_items(r, take_count(r, section), triangles);
    } else if (keyword_is(kw, "Quadrilaterals")) {
      read_items(r, take_count(r, section), quads);
    } else if (keyword_is(kw, "Tetrahedra")) {
      have_tets = true;
      read_items(r, take_count(r, section), tets);
    } else {
      const SkippedSection* skip = nullptr;
      for (const SkippedSection& s : kSkipped)
        if (keyword_is(kw, s.name)) skip = &s;
      if (!skip)
        r.fail("unknown section '" + section +
               "'; its size is not known, so the rest of the file cannot be read");
      int n = take_count(r, section);
      for (long long t = 0; t < static_cast<long long>(n) * skip->tokens; ++t)
        r.take_continued("item of a skipped section");
    }
  }

  // Sections come in any order, so indices are checked once every section is read.
  std::size_t np = points.size() / 3;
  std::vector<Facet> facets;
  std::vector<int> facet_markers;
  FacetSources sources{name, {}, false};
  std::vector<long long> corners;
  auto add_faces = [&](const Items& items, const char* kind) {
    std::size_t k = items.corners;
    for (std::size_t i = 0; i < items.ref.size(); ++i) {
      corners.assign(items.vertex.begin() + i * k, items.vertex.begin() + (i + 1) * k);
      for (long long& c : corners) --c;
      Facet f;
      f.polygons.push_back(make_polygon(corners, np, 1, [&] {
        return at(name, items.line[i]) + ": " + kind + " " + std::to_string(i + 1);
      }));
      facets.push_back(std::move(f));
      facet_markers.push_back(items.ref[i]);
      sources.places.push_back(items.line[i]);
    }
  };
  add_faces(triangles, "triangle");
  add_faces(quads, "quadrilateral");

  // Edges and tetrahedra need distinct corners too; a repeated one is a corrupt item.
  auto add_cells = [&](const Items& items, const char* kind, std::vector<int>& out) {
    std::size_t k = items.corners;
    out.clear();
    out.reserve(items.vertex.size());
    for (std::size_t i = 0; i < items.ref.size(); ++i) {
      auto item = [&] {
        return at(name, items.line[i]) + ": " + kind + " " + std::to_string(i + 1);
      };
      for (std::size_t c = 0; c < k; ++c) {
        int v = checked_vertex(items.vertex[i * k + c] - 1, np, 1, item);
        for (std::size_t d = 0; d < c; ++d)
          if (out[i * k + d] == v)
            throw Error(ErrorKind::Input,
                        item() + " uses vertex " + std::to_string(v + 1) + " twice");
        out.push_back(v);
      }
    }
  };
  std::vector<int> edge_list, tet_list;
  add_cells(edges, "edge", edge_list);
  add_cells(tets, "tetrahedron", tet_list);

  m.first_number = 1;
  m.points = std::move(points);
  m.num_point_attributes = 0;
  m.point_attributes.clear();
  m.point_markers = std::move(point_refs);
  m.facets = std::move(facets);
  m.facet_markers = std::move(facet_markers);
  m.facet_sources = std::move(sources);
  m.edges = std::move(edge_list);
  m.edge_markers = std::move(edges.ref);
  m.tets = std::move(tet_list);
  m.corners_per_tet = 4;
  m.num_tet_attributes = have_tets ? 1 : 0;
  m.tet_attributes.assign(tets.ref.begin(), tets.ref.end());
  m.tet_volumes.clear();
  m.neighbors.clear();
}

void read_medit(const std::string& path, MeshData& m) { parse_medit(read_file(path), path, m); }

void write_medit(const std::string& path, const MeshData& m, const WriteOptions& w) {
  // Boundary faces: the mesh's trifaces, or for a surface without them its facet polygons.
  std::vector<int> tri, tri_ref, quad, quad_ref;
  if (!m.trifaces.empty()) {
    tri = m.trifaces;
    for (std::size_t t = 0; t < m.num_trifaces(); ++t)
      tri_ref.push_back(t < m.triface_markers.size() ? m.triface_markers[t] : 0);
  } else {
    for (std::size_t f = 0; f < m.facets.size(); ++f) {
      int ref = f < m.facet_markers.size() ? m.facet_markers[f] : 0;
      for (std::size_t p = 0; p < m.facets[f].polygons.size(); ++p) {
        const std::vector<int>& poly = m.facets[f].polygons[p];
        if (poly.size() == 3) {
          tri.insert(tri.end(), poly.begin(), poly.end());
          tri_ref.push_back(ref);
        } else if (poly.size() == 4) {
          quad.insert(quad.end(), poly.begin(), poly.end());
          quad_ref.push_back(ref);
        } else if (poly.size() > 4) {
          throw Error(ErrorKind::Input,
                      path + ": facet " + std::to_string(f) + " polygon " + std::to_string(p) +
                          " has " + std::to_string(poly.size()) +
                          " corners; Medit holds only triangles and quadrilaterals");
        }
      }
    }
  }
  if (!w.markers) {
    std::fill(tri_ref.begin(), tri_ref.end(), 0);
    std::fill(quad_ref.begin(), quad_ref.end(), 0);
  }

  std::ofstream out = open_for_writing(path);
  // Medit numbers from 1 whatever -z says.
  auto write_items = [&](const char* keyword, const std::vector<int>& v, std::size_t k,
                         const std::vector<int>& refs) {
    if (refs.empty()) return;
    out << '\n' << keyword << '\n' << refs.size() << '\n';
    for (std::size_t i = 0; i < refs.size(); ++i) {
      for (std::size_t c = 0; c < k; ++c) out << v[i * k + c] + 1 << ' ';
      out << refs[i] << '\n';
    }
  };

  out << "MeshVersionFormatted 1\n\nDimension 3\n\nVertices\n" << m.num_points() << '\n';
  bool point_refs = w.markers && m.point_markers.size() == m.num_points();
  for (std::size_t i = 0; i < m.num_points(); ++i)
    out << format_double(m.points[3 * i]) << ' ' << format_double(m.points[3 * i + 1]) << ' '
        << format_double(m.points[3 * i + 2]) << ' ' << (point_refs ? m.point_markers[i] : 0)
        << '\n';
  write_items("Triangles", tri, 3, tri_ref);
  write_items("Quadrilaterals", quad, 4, quad_ref);

  std::size_t nt = m.num_tets();
  std::vector<int> tet_corners, tet_ref;
  tet_corners.reserve(4 * nt);
  for (std::size_t t = 0; t < nt; ++t) {
    // Only the 4 vertices of second-order (-o2) tets; Medit's plain Tetrahedra have no more.
    for (int c = 0; c < 4; ++c) tet_corners.push_back(m.tets[t * m.corners_per_tet + c]);
    double attr = m.num_tet_attributes > 0 ? m.tet_attributes[t * m.num_tet_attributes] : 0.0;
    tet_ref.push_back(static_cast<int>(std::lround(attr)));
  }
  write_items("Tetrahedra", tet_corners, 4, tet_ref);
  out << "\nEnd\n" << footer(w.command_line);
  finish_writing(out, path);
}

}  // namespace tetmesh::io
