// .poly files (manual 4.1.2): points, facets of several polygons with facet holes, volume
// holes and regions.
#include "io/format_checks.h"
#include "io/plc_parts.h"
#include "io/text_writer.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"

namespace tetmesh::io {
namespace {

std::vector<int> read_polygon(TextReader& r, int first_number, std::size_t num_points,
                              const std::string& entity) {
  if (!r.next_record()) r.fail("unexpected end of file: expected " + entity);
  int corners = detail::take_count(r, "polygon corner count");
  if (corners < 1) r.fail(entity + " has no corners (at least 1 is needed)");
  std::vector<int> polygon;
  polygon.reserve(detail::bounded_count(static_cast<std::size_t>(corners), r, 2));
  for (int k = 0; k < corners; ++k) {
    int written = r.take_int_continued("polygon corner");
    polygon.push_back(detail::point_index(r, written, first_number, num_points, true, entity));
  }
  detail::expect_record_end(r, "the " + std::to_string(corners) + " corners of " + entity);
  return polygon;
}

}  // namespace

void parse_poly(std::string_view text, const std::string& name, MeshData& m) {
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
  facets.reserve(detail::bounded_count(static_cast<std::size_t>(num_facets), r, 6));
  for (int f = 0; f < num_facets; ++f) {
    std::string facet_name = "facet " + std::to_string(f + 1);
    if (!r.next_record()) r.fail("unexpected end of file: expected " + facet_name);
    lines.push_back(r.line());
    int num_polygons = detail::take_count(r, "polygon count");
    int num_holes = r.at_record_end() ? 0 : detail::take_count(r, "facet hole count");
    int marker = r.at_record_end() ? 0 : r.take_int("facet boundary marker");
    detail::expect_record_end(r, "the header of " + facet_name);

    Facet facet;
    facet.polygons.reserve(detail::bounded_count(static_cast<std::size_t>(num_polygons), r, 4));
    for (int p = 0; p < num_polygons; ++p)
      facet.polygons.push_back(read_polygon(r, first_number, num_points,
                                            facet_name + " polygon " + std::to_string(p + 1)));
    detail::read_hole_points(r, num_holes, facet_name + " hole", facet.holes);
    facets.push_back(std::move(facet));
    // Markers on facet lines count only when the header says the file has them (as TetGen).
    if (has_markers) markers.push_back(marker);
  }

  detail::finish_reading_plc(r, m, std::move(head.points), std::move(facets), std::move(markers),
                             std::move(lines));
}

void read_poly(const std::string& path, MeshData& m) {
  detail::read_plc_file(path, m, parse_poly);
}

void write_poly(const std::string& path, const MeshData& m, const WriteOptions& w) {
  std::string out;
  const bool write_markers = detail::begin_writing_plc(out, m, w, path);
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    const Facet& facet = m.facets[f];
    if (facet.holes.size() % 3 != 0)
      throw Error(ErrorKind::Input, path + ": facet " + std::to_string(f + 1) +
                                        " has a hole array not a multiple of 3");
    out += std::to_string(facet.polygons.size()) + "  " + std::to_string(facet.holes.size() / 3);
    if (write_markers) out += "  " + std::to_string(m.facet_markers[f]);
    out += "\n";
    for (const std::vector<int>& polygon : facet.polygons) {
      out += std::to_string(polygon.size());
      for (int v : polygon)
        out += "  " + std::to_string(static_cast<long long>(v) + w.first_number);
      out += "\n";
    }
    for (std::size_t h = 0; h < facet.holes.size() / 3; ++h) {
      out += detail::padded(static_cast<long long>(h) + w.first_number, 4);
      for (int k = 0; k < 3; ++k) out += "  " + format_double(facet.holes[3 * h + k]);
      out += "\n";
    }
  }
  detail::finish_writing_plc(out, m, w, path);
}

}  // namespace tetmesh::io
