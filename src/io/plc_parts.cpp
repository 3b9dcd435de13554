#include "io/plc_parts.h"

#include "io/format_checks.h"
#include "io/write_text_file.h"
#include "io/text_writer.h"
#include "tetmesh/error.h"

namespace tetmesh::io::detail {

NodeList read_plc_points(TextReader& r, const MeshData& m) {
  NodeList list = read_node_list(r);
  if (list.points.empty() && m.points.empty())
    r.fail("part 1 lists no points and no points are loaded (read the .node file first)");
  return list;
}

void read_hole_points(TextReader& r, int count, const std::string& entity,
                      std::vector<double>& holes) {
  holes.reserve(holes.size() + 3 * bounded_count(static_cast<std::size_t>(count), r, 8));
  for (int i = 0; i < count; ++i) {
    std::string what = entity + " " + std::to_string(i + 1);
    if (!r.next_record()) r.fail("unexpected end of file: expected " + what);
    r.take_int("hole number");  // a label only: nothing refers to holes by number
    for (int k = 0; k < 3; ++k) holes.push_back(r.take_double("hole coordinate"));
    expect_record_end(r, what);
  }
}

std::vector<double> read_volume_holes(TextReader& r) {
  std::vector<double> holes;
  if (!r.next_record()) return holes;
  int count = take_count(r, "hole count");
  expect_record_end(r, "the hole count");
  read_hole_points(r, count, "volume hole", holes);
  return holes;
}

std::vector<double> read_regions(TextReader& r) {
  std::vector<double> regions;
  if (!r.next_record()) return regions;
  int count = take_count(r, "region count");
  expect_record_end(r, "the region count");
  regions.reserve(5 * bounded_count(static_cast<std::size_t>(count), r, 10));
  for (int i = 0; i < count; ++i) {
    std::string what = "region " + std::to_string(i + 1);
    if (!r.next_record()) r.fail("unexpected end of file: expected " + what);
    r.take_int("region number");
    for (int k = 0; k < 3; ++k) regions.push_back(r.take_double("region coordinate"));
    double attribute = r.take_double("region attribute");
    double max_volume = r.at_record_end() ? attribute : r.take_double("region volume bound");
    regions.push_back(attribute);
    regions.push_back(max_volume);
    expect_record_end(r, what);
  }
  return regions;
}

PlcHead read_plc_head(TextReader& r, const MeshData& m) {
  PlcHead head;
  head.points = read_plc_points(r, m);
  const bool own_points = head.points.first_number >= 0;
  head.num_points = own_points ? head.points.points.size() / 3 : m.num_points();
  head.first_number = own_points ? head.points.first_number : m.first_number;
  if (!r.next_record()) r.fail("unexpected end of file: expected the facet-list header");
  head.num_facets = take_count(r, "facet count");
  head.has_markers = take_flag(r, "facet boundary-marker flag");
  expect_record_end(r, "the facet-list header");
  return head;
}

void finish_reading_plc(TextReader& r, MeshData& m, NodeList&& points,
                        std::vector<Facet>&& facets, std::vector<int>&& facet_markers,
                        std::vector<long long>&& facet_lines) {
  std::vector<double> holes = read_volume_holes(r);
  std::vector<double> regions = read_regions(r);
  if (points.first_number >= 0) {
    m.first_number = points.first_number;
    m.points = std::move(points.points);
    m.num_point_attributes = points.num_attributes;
    m.point_attributes = std::move(points.attributes);
    m.point_markers = std::move(points.markers);
  }
  m.facets = std::move(facets);
  m.facet_markers = std::move(facet_markers);
  m.facet_sources.file = r.name();
  m.facet_sources.places = std::move(facet_lines);
  m.facet_sources.bytes = false;
  m.holes = std::move(holes);
  m.regions = std::move(regions);
}

void read_plc_file(const std::string& path, MeshData& m,
                   void (*parse)(std::string_view, const std::string&, MeshData&)) {
  std::string text = read_file(path);
  if (declares_no_points(text)) read_node(sibling_path(path, ".node"), m);
  parse(text, path, m);
}

bool begin_writing_plc(std::string& out, const MeshData& m, const WriteOptions& w,
                       const std::string& path) {
  if (!m.facet_markers.empty() && m.facet_markers.size() != m.facets.size())
    throw Error(ErrorKind::Input, path + ": " + std::to_string(m.facet_markers.size()) +
                                      " facet markers for " + std::to_string(m.facets.size()) +
                                      " facets");
  const bool write_markers = w.markers && !m.facet_markers.empty();
  out += "# Part 1 - node list\n";
  append_node_list(out, m.points, m.num_point_attributes, m.point_attributes, m.point_markers, w,
                   path);
  out += "\n# Part 2 - facet list\n" + std::to_string(m.facets.size()) + "  " +
         (write_markers ? "1" : "0") + "\n";
  return write_markers;
}

void finish_writing_plc(std::string& out, const MeshData& m, const WriteOptions& w,
                        const std::string& path) {
  if (m.holes.size() % 3 != 0 || m.regions.size() % 5 != 0)
    throw Error(ErrorKind::Input, path + ": hole or region array size is not a multiple of 3 / 5");
  out += "\n# Part 3 - hole list\n" + std::to_string(m.num_holes()) + "\n";
  for (std::size_t i = 0; i < m.num_holes(); ++i) {
    out += padded(static_cast<long long>(i) + w.first_number, 4);
    for (int k = 0; k < 3; ++k) out += "  " + format_double(m.holes[3 * i + k]);
    out += "\n";
  }
  out += "\n# Part 4 - region list\n" + std::to_string(m.num_regions()) + "\n";
  for (std::size_t i = 0; i < m.num_regions(); ++i) {
    out += padded(static_cast<long long>(i) + w.first_number, 4);
    for (int k = 0; k < 5; ++k) out += "  " + format_double(m.regions[5 * i + k]);
    out += "\n";
  }
  out += footer(w.command_line);
  write_text_file(path, out);
}

}  // namespace tetmesh::io::detail

namespace tetmesh::io::detail {

bool declares_no_points(std::string_view text) {
  TextReader r(text, "");
  try {
    return r.next_record() && r.take_int("point count") == 0;
  } catch (const Error&) {
    return false;  // parse_poly / parse_smesh report the bad header with the file's name
  }
}

std::string sibling_path(const std::string& path, const std::string& extension) {
  std::size_t slash = path.find_last_of("/\\");
  std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return path + extension;
  return path.substr(0, dot) + extension;
}

}  // namespace tetmesh::io::detail
