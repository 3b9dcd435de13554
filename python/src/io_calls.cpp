// _read(path) -> fields and _write(path, fields, first_number, markers): the library's
// by-extension dispatcher (tetmesh/io.h), GIL released during the file work.
#include <string>
#include <utility>

#include "bindings.h"
#include "convert.h"
#include "tetmesh/io.h"

namespace tetmesh::python {

void bind_io(py::module_& m) {
  m.def(
      "_read",
      [](const std::string& path) {
        MeshData mesh;
        {
          py::gil_scoped_release release;
          mesh = io::read_by_extension(path);
        }
        return mesh_to_dict(std::move(mesh));
      },
      py::arg("path"));
  m.def(
      "_write",
      [](const std::string& path, const py::dict& fields, int first_number, bool markers,
         const std::string& command_line) {
        const MeshData mesh = mesh_from_dict(fields);
        io::WriteOptions w;
        w.first_number = first_number;
        w.markers = markers;
        w.command_line = command_line;
        py::gil_scoped_release release;
        io::write_by_extension(path, mesh, w);
      },
      py::arg("path"), py::arg("fields"), py::arg("first_number"), py::arg("markers"),
      py::arg("command_line"));
}

}  // namespace tetmesh::python
