#include "errors.h"

#include <new>
#include <string>

#include "tetmesh/error.h"

namespace tetmesh::python {
namespace py = pybind11;

void bind_errors(py::module_& m) {
  // Created once per process and never freed, as pybind11 does for its own exception types.
  static PyObject* error_type = PyErr_NewExceptionWithDoc(
      "tetmesh.Error",
      "A failure reported by the tetmesh library.\n\n"
      "kind: 'usage', 'io', 'input', 'infeasible', 'not implemented', 'cancelled' or 'internal';\n"
      "message: the library's message (also str(error)).",
      PyExc_RuntimeError, nullptr);
  if (!error_type) throw py::error_already_set();
  PyObject_SetAttrString(error_type, "kind", Py_None);
  m.attr("Error") = py::handle(error_type);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      py::object error = py::reinterpret_borrow<py::object>(error_type)(e.what());
      error.attr("kind") = to_string(e.kind());
      error.attr("message") = e.what();
      PyErr_SetObject(error_type, error.ptr());
    }
  });
  // For the tests: throws from C++ what `what` names ("bad_alloc" or an ErrorKind name), so
  // the translation of kinds the library raises only in rare situations is checked too.
  m.def("_throw_for_test", [](const std::string& what) {
    if (what == "bad_alloc") throw std::bad_alloc();
    for (ErrorKind kind : {ErrorKind::Usage, ErrorKind::Io, ErrorKind::Input, ErrorKind::Infeasible,
                           ErrorKind::NotImplemented, ErrorKind::Cancelled, ErrorKind::Internal})
      if (what == to_string(kind)) throw Error(kind, "test message");
    throw py::value_error("_throw_for_test: unknown kind '" + what + "'");
  });
}

}  // namespace tetmesh::python
