// Geomview OFF (manual 4.2.1): "[ST][C][N]OFF", counts "nv nf [ne]", one vertex per line,
// then one face per line "n v1 ... vn [color]". Read line by line so that the optional
// per-vertex normals/colors and per-face colors are simply ignored. 0-based indices.
#include <algorithm>
#include <string>

#include "io/surface_polygon.h"
#include "io/text_reader.h"
#include "io/text_writer.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"

namespace tetmesh::io {
namespace {

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// Checks the letters before "OFF"; 4OFF / nOFF (other dimensions) cannot describe a 3D surface.
void check_off_prefix(TextReader& r, std::string_view keyword) {
  std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)
    r.fail("'" + std::string(keyword) + "' files (not 3-dimensional) are not supported");
  if (prefix.size() >= 2 && prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
  for (char c : prefix) {
    if (c != 'C' && c != 'N')
      r.fail("unknown OFF header keyword '" + std::string(keyword.substr(0, 40)) + "'");
  }
}

int take_count(TextReader& r, std::string_view token, const char* what) {
  int n = r.to_int(token, what);
  if (n < 0) r.fail(std::string(what) + " " + std::to_string(n) + " is negative");
  return n;
}

std::string where(const TextReader& r) { return r.name() + ":" + std::to_string(r.line()); }

}  // namespace

void parse_off(std::string_view text, const std::string& name, MeshData& m) {
  TextReader r(text, name);
  if (!r.next_record()) r.fail("empty file; expected an OFF header");
  std::string_view first = r.take("OFF header");
  int nv = 0;
  if (ends_with(first, "OFF")) {
    check_off_prefix(r, first);
    std::string_view t = r.take_continued("vertex count");
    if (t == "BINARY") r.fail("binary OFF files are not supported");
    nv = take_count(r, t, "vertex count");
  } else {
    nv = take_count(r, first, "vertex count");  // the OFF keyword is optional
  }
  int nf = take_count(r, r.take_continued("face count"), "face count");
  if (!r.at_record_end()) r.take_int("edge count");  // present in most files, unused

  std::vector<double> points;
  // Each vertex needs at least "x y z\n" (6 bytes): never trust the header for memory.
  points.reserve(3 * std::min<std::size_t>(nv, r.remaining_bytes() / 6));
  for (int i = 0; i < nv; ++i) {
    if (!r.next_record())
      r.fail("file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    points.push_back(r.take_double("vertex x coordinate"));
    points.push_back(r.take_double("vertex y coordinate"));
    points.push_back(r.take_double("vertex z coordinate"));
  }

  std::size_t num_points = points.size() / 3;
  std::vector<Facet> facets;
  facets.reserve(std::min<std::size_t>(nf, r.remaining_bytes() / 8));
  FacetSources sources{name, {}, false};
  sources.places.reserve(facets.capacity());
  std::vector<long long> corners;
  for (int f = 0; f < nf; ++f) {
    if (!r.next_record())
      r.fail("file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    sources.places.push_back(r.line());
    auto entity = [&] { return "face " + std::to_string(f); };
    int n = r.take_int("number of face corners");
    if (n < 0) r.fail(entity() + " has a negative number of corners (" + std::to_string(n) + ")");
    corners.clear();
    for (int k = 0; k < n; ++k) {
      if (r.at_record_end())
        r.fail(entity() + " lists " + std::to_string(k) + " of its " + std::to_string(n) +
               " corners");
      corners.push_back(r.take_int("vertex index"));
    }
    Facet facet;
    facet.polygons.push_back(
        make_polygon(corners, num_points, 0, [&] { return where(r) + ": " + entity(); }));
    facets.push_back(std::move(facet));
  }

  install_surface(m, std::move(points), std::move(facets), std::move(sources));
}

void read_off(const std::string& path, MeshData& m) { parse_off(read_file(path), path, m); }

void write_off(const std::string& path, const MeshData& m, const WriteOptions& w) {
  // Boundary triangles of a mesh; for a surface without them, its facet polygons.
  std::vector<std::vector<int>> faces;
  if (!m.trifaces.empty()) {
    for (std::size_t t = 0; t < m.num_trifaces(); ++t)
      faces.push_back({m.trifaces[3 * t], m.trifaces[3 * t + 1], m.trifaces[3 * t + 2]});
  } else {
    for (const Facet& f : m.facets)
      for (const auto& p : f.polygons)
        if (p.size() >= 3) faces.push_back(p);
  }

  std::ofstream out = open_for_writing(path);
  out << "OFF\n" << m.num_points() << ' ' << faces.size() << " 0\n";
  for (std::size_t i = 0; i < m.num_points(); ++i)
    out << format_double(m.points[3 * i]) << ' ' << format_double(m.points[3 * i + 1]) << ' '
        << format_double(m.points[3 * i + 2]) << '\n';
  for (const auto& face : faces) {
    out << face.size();
    for (int v : face) out << ' ' << v;  // OFF is always 0-based, whatever -z says
    out << '\n';
  }
  out << footer(w.command_line);
  finish_writing(out, path);
}

}  // namespace tetmesh::io
