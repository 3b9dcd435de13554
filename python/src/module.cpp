// The extension module tetmesh._tetmesh; the package tetmesh (python/tetmesh/) wraps it.
#include "bindings.h"
#include "errors.h"

PYBIND11_MODULE(_tetmesh, m) {
  m.doc() = "tetmesh C++ library bindings (use the tetmesh package, not this module)";
  m.attr("__version__") = TETMESH_VERSION;
  tetmesh::python::bind_errors(m);
  tetmesh::python::bind_tetrahedralize(m);
  tetmesh::python::bind_io(m);
  tetmesh::python::bind_check(m);
}
