// .ele files (manual 4.1.4): "<#tets> <4|10> <#attributes>", then
// "<i> <corner 1> ... <corner 4 or 10> [attributes]".
#include <vector>

#include "io/file_text.h"
#include "io/format_checks.h"
#include "io/node_list.h"
#include "io/text_writer.h"
#include "io/write_text_file.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"

namespace tetmesh::io {

void parse_ele(std::string_view text, const std::string& name, MeshData& m) {
  TextReader r(text, name);
  if (!r.next_record()) r.fail("empty file: expected the header '<#tetrahedra> <4|10> <#attr>'");
  int count = detail::take_count(r, "tetrahedron count");
  int corners = r.at_record_end() ? 4 : r.take_int("nodes per tetrahedron");
  if (corners != 4 && corners != 10)
    r.fail("nodes per tetrahedron must be 4 or 10, found " + std::to_string(corners));
  int num_attributes = r.at_record_end() ? 0 : detail::take_count(r, "attribute count");
  detail::expect_record_end(r, "the header");

  bool points_known = !m.points.empty();
  std::size_t room = detail::bounded_count(static_cast<std::size_t>(count), r, 2 * (corners + 1));
  std::vector<int> tets;
  std::vector<double> attributes;
  tets.reserve(room * corners);
  attributes.reserve(detail::bounded_count(room * num_attributes, r, 2));
  detail::ItemNumbering numbering("tetrahedron");
  for (int i = 0; i < count; ++i) {
    int number = numbering.next(r, i, count, "tetrahedra");
    std::string entity = "tetrahedron " + std::to_string(number);
    for (int k = 0; k < corners; ++k)
      tets.push_back(detail::point_index(r, r.take_int("tetrahedron corner"), m.first_number,
                                         m.num_points(), points_known, entity));
    for (int k = 0; k < num_attributes; ++k)
      attributes.push_back(r.take_double("tetrahedron attribute"));
    detail::expect_record_end(r, entity);
  }
  detail::expect_end_of_text(r, "the tetrahedra the header declares");
  m.tets = std::move(tets);
  m.corners_per_tet = corners;
  m.num_tet_attributes = num_attributes;
  m.tet_attributes = std::move(attributes);
}

void read_ele(const std::string& path, MeshData& m) {
  parse_ele(detail::FileText(path).view(), path, m);
}

namespace {
constexpr std::size_t kLineSlack = detail::kMaxIntChars + 8;  // the number column and '\n'
}  // namespace

void write_ele(const std::string& path, const MeshData& m, const WriteOptions& w) {
  int corners = m.corners_per_tet;
  if ((corners != 4 && corners != 10) || m.tets.size() % corners != 0 || m.num_tet_attributes < 0 ||
      m.tet_attributes.size() != m.num_tets() * static_cast<std::size_t>(m.num_tet_attributes))
    throw Error(ErrorKind::Input, path + ": inconsistent tetrahedron arrays (" +
                                      std::to_string(m.tets.size()) + " corner indices, " +
                                      std::to_string(corners) + " per tetrahedron, " +
                                      std::to_string(m.tet_attributes.size()) + " attributes)");
  std::size_t n = m.num_tets();
  detail::StreamingTextFile file(path);
  std::string& out = file.text();
  out = std::to_string(n) + "  " + std::to_string(corners) + "  " +
        std::to_string(m.num_tet_attributes) + "\n";
  const std::size_t na = static_cast<std::size_t>(m.num_tet_attributes);
  const std::size_t cn = static_cast<std::size_t>(corners);
  const std::size_t line_room = kLineSlack + cn * (1 + detail::kMaxIntChars) + na * (4 + detail::kMaxDoubleChars);
  detail::write_lines(file, n, line_room, [&](std::size_t begin, std::size_t end, char* p) {
    for (std::size_t t = begin; t < end; ++t) {
      p = detail::put_padded(p, static_cast<long long>(t) + w.first_number, 5);
      *p++ = ' ';
      *p++ = ' ';
      for (std::size_t k = 0; k < cn; ++k) {
        *p++ = ' ';
        p = detail::put_padded(p, static_cast<long long>(m.tets[t * cn + k]) + w.first_number, 5);
      }
      for (std::size_t k = 0; k < na; ++k) {
        for (int s = 0; s < 4; ++s) *p++ = ' ';
        p = detail::put_double(p, m.tet_attributes[t * na + k]);
      }
      *p++ = '\n';
    }
    return p;
  });
  out += footer(w.command_line);
  file.finish();
}

}  // namespace tetmesh::io
