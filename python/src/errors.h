// tetmesh.Error (a RuntimeError with `kind` and `message`) and the translation of C++ exceptions.
#pragma once

#include <pybind11/pybind11.h>

namespace tetmesh::python {

// Creates tetmesh.Error in `m` and registers the translator: tetmesh::Error -> tetmesh.Error
// with kind = to_string(kind); std::bad_alloc -> MemoryError (pybind11's own translation).
void bind_errors(pybind11::module_& m);

}  // namespace tetmesh::python
