// .node files (manual 4.1.1) and -i point files, which use the same format.
#include <string>
#include <vector>

#include "io/file_text.h"
#include "io/format_checks.h"
#include "io/node_list.h"
#include "io/text_writer.h"
#include "io/write_text_file.h"
#include "tetmesh/io.h"

namespace tetmesh::io {

void parse_node(std::string_view text, const std::string& name, MeshData& m,
                std::vector<std::string>& warnings) {
  TextReader r(text, name);
  detail::NodeList list = detail::read_node_list(r, /*rest_is_points=*/true);
  detail::expect_end_of_text(r, "the points the header declares");
  m.points = std::move(list.points);
  m.num_point_attributes = list.num_attributes;
  m.point_attributes = std::move(list.attributes);
  m.point_markers = std::move(list.markers);
  if (list.first_number >= 0) m.first_number = list.first_number;
  warnings.insert(warnings.end(), list.warnings.begin(), list.warnings.end());
}

void parse_node(std::string_view text, const std::string& name, MeshData& m) {
  std::vector<std::string> ignored;
  parse_node(text, name, m, ignored);
}

void parse_add_node(std::string_view text, const std::string& name, MeshData& m) {
  TextReader r(text, name);
  detail::NodeList list = detail::read_node_list(r, /*rest_is_points=*/true);
  detail::expect_end_of_text(r, "the points the header declares");
  // Markers of inserted points carry no meaning for -i; numbering is the file's own.
  m.add_points = std::move(list.points);
  m.num_add_point_attributes = list.num_attributes;
  m.add_point_attributes = std::move(list.attributes);
}

void read_node(const std::string& path, MeshData& m) {
  parse_node(detail::FileText(path).view(), path, m);
}

void read_node(const std::string& path, MeshData& m, std::vector<std::string>& warnings) {
  parse_node(detail::FileText(path).view(), path, m, warnings);
}

void read_add_node(const std::string& path, MeshData& m) {
  parse_add_node(detail::FileText(path).view(), path, m);
}

void write_node(const std::string& path, const MeshData& m, const WriteOptions& w) {
  // Streamed: a million-point .node is ~75 MB of text.
  detail::StreamingTextFile file(path);
  detail::write_node_list(file, m.points, m.num_point_attributes, m.point_attributes,
                          m.point_markers, w, path);
  file.text() += footer(w.command_line);
  file.finish();
}

}  // namespace tetmesh::io
