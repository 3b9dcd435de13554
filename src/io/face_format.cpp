// .face files (manual 4.1.5): "<#faces> [markers 0|1]", then "<i> <a> <b> <c> [marker]".
// Columns after those (TetGen 1.5's -nn adjacent tetrahedra) are ignored.
#include "io/file_text.h"
#include "io/format_checks.h"
#include "io/node_list.h"
#include "io/text_writer.h"
#include "io/write_text_file.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"

namespace tetmesh::io {

void parse_face(std::string_view text, const std::string& name, MeshData& m) {
  TextReader r(text, name);
  if (!r.next_record()) r.fail("empty file: expected the header '<#faces> <markers 0|1>'");
  int count = detail::take_count(r, "face count");
  bool has_markers = detail::take_flag(r, "boundary-marker flag");
  detail::expect_record_end(r, "the header");

  bool points_known = !m.points.empty();
  std::size_t room = detail::bounded_count(static_cast<std::size_t>(count), r, 8);
  std::vector<int> faces;
  std::vector<int> markers;
  faces.reserve(room * 3);
  if (has_markers) markers.reserve(room);
  detail::ItemNumbering numbering("face");
  for (int i = 0; i < count; ++i) {
    int number = numbering.next(r, i, count, "faces");
    std::string entity = "face " + std::to_string(number);
    for (int k = 0; k < 3; ++k)
      faces.push_back(detail::point_index(r, r.take_int("face corner"), m.first_number,
                                          m.num_points(), points_known, entity));
    if (has_markers) markers.push_back(r.take_int("face boundary marker"));
    while (!r.at_record_end()) r.take("adjacency column");  // -nn output, not kept
  }
  detail::expect_end_of_text(r, "the faces the header declares");
  m.trifaces = std::move(faces);
  m.triface_markers = std::move(markers);
}

void read_face(const std::string& path, MeshData& m) {
  parse_face(detail::FileText(path).view(), path, m);
}

void write_face(const std::string& path, const MeshData& m, const WriteOptions& w) {
  if (m.trifaces.size() % 3 != 0 ||
      (!m.triface_markers.empty() && m.triface_markers.size() != m.num_trifaces()))
    throw Error(ErrorKind::Input, path + ": inconsistent face arrays (" +
                                      std::to_string(m.trifaces.size()) + " corner indices, " +
                                      std::to_string(m.triface_markers.size()) + " markers)");
  bool write_markers = w.markers && !m.triface_markers.empty();
  std::size_t n = m.num_trifaces();
  detail::StreamingTextFile file(path);
  file.text() = std::to_string(n) + "  " + (write_markers ? "1" : "0") + "\n";
  const std::size_t line_room = 5 * detail::kMaxIntChars + 16;
  detail::write_lines(file, n, line_room, [&](std::size_t begin, std::size_t end, char* p) {
    for (std::size_t f = begin; f < end; ++f) {
      p = detail::put_padded(p, static_cast<long long>(f) + w.first_number, 5);
      *p++ = ' ';
      for (int k = 0; k < 3; ++k) {
        *p++ = ' ';
        *p++ = ' ';
        p = detail::put_padded(p, static_cast<long long>(m.trifaces[3 * f + k]) + w.first_number,
                               4);
      }
      if (write_markers) {
        *p++ = ' ';
        *p++ = ' ';
        p = detail::put_padded(p, m.triface_markers[f], 0);
      }
      *p++ = '\n';
    }
    return p;
  });
  file.text() += footer(w.command_line);
  file.finish();
}

}  // namespace tetmesh::io
