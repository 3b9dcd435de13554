// _tetrahedralize(fields, switches) -> (fields, log lines): the library call, GIL released.
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "bindings.h"
#include "convert.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::python {

void bind_tetrahedralize(py::module_& m) {
  m.def(
      "_tetrahedralize",
      [](const py::dict& fields, const std::string& switches) {
        const MeshData in = mesh_from_dict(fields);
        std::vector<std::string> log;
        MeshData out;
        {
          // The sink only appends to a C++ vector, so no Python object is touched while the
          // GIL is released and other Python threads (or meshes) run meanwhile.
          py::gil_scoped_release release;
          out = tetrahedralize(switches, in,
                               [&log](std::string_view line) { log.emplace_back(line); });
        }
        return py::make_tuple(mesh_to_dict(std::move(out)), py::cast(log));
      },
      py::arg("fields"), py::arg("switches"));
}

}  // namespace tetmesh::python
