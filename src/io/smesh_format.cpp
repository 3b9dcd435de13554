// .smesh files (manual 4.1.3): like .poly, but every facet is one polygon without holes,
// written "<n> <corner 1> ... <corner n> [boundary marker]" (the list may span lines).
#include "io/format_checks.h"
#include "io/plc_parts.h"
#include "io/text_writer.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"

namespace tetmesh::io {

void parse_smesh(std::string_view text, const std::string& name, MeshData& m) {
  TextReader r(text, name);
  detail::PlcHead head = detail::read_plc_head(r, m);
  const std::size_t num_points = head.num_points;
  const int first_number = head.first_number;
  const int num_facets = head.num_facets;
  const bool has_markers = head.has_markers;

  std::vector<Facet> facets;
  std::vector<int> markers;
  std::vector<long long> lines;  // of each facet's first record
  lines.reserve(facets.capacity());
  facets.reserve(detail::bounded_count(static_cast<std::size_t>(num_facets), r, 4));
  for (int f = 0; f < num_facets; ++f) {
    std::string facet_name = "facet " + std::to_string(f + 1);
    if (!r.next_record()) r.fail("unexpected end of file: expected " + facet_name);
    lines.push_back(r.line());
    int corners = detail::take_count(r, "facet corner count");
    if (corners < 1) r.fail(facet_name + " has no corners (at least 1 is needed)");
    std::vector<int> polygon;
    polygon.reserve(detail::bounded_count(static_cast<std::size_t>(corners), r, 2));
    for (int k = 0; k < corners; ++k) {
      int written = r.take_int_continued("facet corner");
      polygon.push_back(
          detail::point_index(r, written, first_number, num_points, true, facet_name));
    }
    if (has_markers) markers.push_back(r.at_record_end() ? 0 : r.take_int("facet boundary marker"));
    detail::expect_record_end(r, "the " + std::to_string(corners) + " corners of " + facet_name +
                                     (has_markers ? " and its marker" : ""));
    Facet facet;
    facet.polygons.push_back(std::move(polygon));
    facets.push_back(std::move(facet));
  }

  detail::finish_reading_plc(r, m, std::move(head.points), std::move(facets), std::move(markers),
                             std::move(lines));
}

void read_smesh(const std::string& path, MeshData& m) {
  detail::read_plc_file(path, m, parse_smesh);
}

void write_smesh(const std::string& path, const MeshData& m, const WriteOptions& w) {
  std::string out;
  const bool write_markers = detail::begin_writing_plc(out, m, w, path);
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    const Facet& facet = m.facets[f];
    if (facet.polygons.size() != 1 || !facet.holes.empty())
      throw Error(ErrorKind::Input,
                  path + ": facet " + std::to_string(f + 1) + " has " +
                      std::to_string(facet.polygons.size()) + " polygons and " +
                      std::to_string(facet.holes.size() / 3) +
                      " holes; a .smesh facet is exactly one polygon without holes (use .poly)");
    const std::vector<int>& polygon = facet.polygons[0];
    out += std::to_string(polygon.size());
    for (int v : polygon) out += "  " + std::to_string(static_cast<long long>(v) + w.first_number);
    if (write_markers) out += "    " + std::to_string(m.facet_markers[f]);
    out += "\n";
  }
  detail::finish_writing_plc(out, m, w, path);
}

}  // namespace tetmesh::io
