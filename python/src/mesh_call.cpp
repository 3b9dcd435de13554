// _tetrahedralize(fields, switches, progress) -> (fields, log lines): the library call, with
// the GIL released while it runs.
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.h"
#include "convert.h"
#include "tetmesh/error.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::python {

void bind_tetrahedralize(py::module_& m) {
  m.def(
      "_tetrahedralize",
      [](const py::dict& fields, const std::string& switches, const py::object& progress) {
        const MeshData in = mesh_from_dict(fields);
        std::vector<std::string> log;
        // The Python exception (KeyboardInterrupt, or one the progress callable raised) that
        // cancelled the run; raised again in place of the library's Error{Cancelled}.
        std::optional<py::error_already_set> stopped_by;
        // Called on this thread at most about every 1% of a phase: takes the GIL back to
        // deliver signals (Ctrl-C cancels) and to call the user's progress(phase, fraction),
        // whose False cancels the run.
        auto on_progress = [&](std::string_view phase, double fraction) {
          py::gil_scoped_acquire acquire;
          try {
            bool keep_going = true;
            if (!progress.is_none()) {
              py::object r = progress(py::str(phase.data(), phase.size()), fraction);
              keep_going = r.is_none() || r.cast<bool>();
            }
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            return keep_going;
          } catch (py::error_already_set& e) {
            stopped_by.emplace(std::move(e));
            return false;
          } catch (const py::cast_error&) {
            PyErr_SetString(PyExc_TypeError, "progress: return True, False or None");
            stopped_by.emplace();  // takes the error just set
            return false;
          }
        };
        MeshData out;
        try {
          // The sink only appends to a C++ vector: no Python object is touched without the GIL.
          py::gil_scoped_release release;
          out = tetrahedralize(
              switches, in, [&log](std::string_view line) { log.emplace_back(line); }, on_progress);
        } catch (const Error& e) {
          if (e.kind() == ErrorKind::Cancelled && stopped_by) throw std::move(*stopped_by);
          throw;
        }
        return py::make_tuple(mesh_to_dict(std::move(out)), py::cast(log));
      },
      py::arg("fields"), py::arg("switches"), py::arg("progress"));
}

}  // namespace tetmesh::python
