// Gid .msh (-G; manual section 2.3.2, "Other Mesh Viewers"): a "mesh" header line, then the nodes
// between "Coordinates" and "End coordinates" and the elements between "Elements" and
// "End elements". -G writes two: the tets (xxx.1.msh) and the boundary faces of the .face
// file (xxx.1.face.msh), each listing every node so either loads alone. Gid identifiers are
// positive, so both lists number from 1 whatever -z says. The region attribute of a tet and
// the marker of a face, when there is one, become the element's material number.
#include <cmath>

#include "io/text_writer.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"

namespace tetmesh::io {
namespace {

void write_coordinates(std::ofstream& out, const MeshData& m) {
  out << "Coordinates\n";
  for (std::size_t i = 0; i < m.num_points(); ++i)
    out << i + 1 << ' ' << format_double(m.points[3 * i]) << ' '
        << format_double(m.points[3 * i + 1]) << ' ' << format_double(m.points[3 * i + 2]) << '\n';
  out << "End coordinates\n";
}

}  // namespace

void write_gid(const std::string& path, const MeshData& m, const WriteOptions& w) {
  std::ofstream out = open_for_writing(path);
  out << "mesh dimension 3 ElemType Tetrahedra Nnode 4\n";
  write_coordinates(out, m);
  out << "Elements\n";
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    out << t + 1;
    for (int c = 0; c < 4; ++c) out << ' ' << m.tets[t * m.corners_per_tet + c] + 1;
    if (m.num_tet_attributes > 0)
      out << ' ' << std::lround(m.tet_attributes[t * m.num_tet_attributes]);
    out << '\n';
  }
  out << "End elements\n" << footer(w.command_line);
  finish_writing(out, path);
}

void write_gid_faces(const std::string& path, const MeshData& m, const WriteOptions& w) {
  if (m.trifaces.size() % 3 != 0 ||
      (!m.triface_markers.empty() && m.triface_markers.size() != m.num_trifaces()))
    throw Error(ErrorKind::Input, path + ": inconsistent face arrays (" +
                                      std::to_string(m.trifaces.size()) + " corner indices, " +
                                      std::to_string(m.triface_markers.size()) + " markers)");
  const bool markers = w.markers && !m.triface_markers.empty();  // -B drops them, as in .face
  std::ofstream out = open_for_writing(path);
  out << "mesh dimension 3 ElemType Triangle Nnode 3\n";
  write_coordinates(out, m);
  out << "Elements\n";
  for (std::size_t f = 0; f < m.num_trifaces(); ++f) {
    out << f + 1;
    for (int c = 0; c < 3; ++c) out << ' ' << m.trifaces[3 * f + c] + 1;
    if (markers) out << ' ' << m.triface_markers[f];
    out << '\n';
  }
  out << "End elements\n" << footer(w.command_line);
  finish_writing(out, path);
}

}  // namespace tetmesh::io
