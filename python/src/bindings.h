// The parts of the _tetmesh extension module, each defined in its own file.
#pragma once

#include <pybind11/pybind11.h>

namespace tetmesh::python {

namespace py = pybind11;

void bind_tetrahedralize(py::module_& m);  // mesh_call.cpp
void bind_io(py::module_& m);              // io_calls.cpp
void bind_check(py::module_& m);           // check_call.cpp (a stub without tetverify)

}  // namespace tetmesh::python
