# The Python module `import tetmesh`: pybind11 bindings (src/) over the static libraries, and
# the pure-Python part of the package (tetmesh/). Both land in ${CMAKE_BINARY_DIR}/python/tetmesh,
# so PYTHONPATH=${CMAKE_BINARY_DIR}/python imports the package straight from the build tree.
# Skipped, with a message, when Python 3 or pybind11 is missing; the tests in tests/python are
# registered anyway and then fail, as they should.

# A sanitized or fuzzing build would need the sanitizer runtimes preloaded into Python.
if(TETMESH_SANITIZE OR TETMESH_FUZZ)
  return()
endif()

# Debian's interpreter has numpy, pybind11 and meshio; the python3 first on PATH may not.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "tetmesh: Python module not built (Python3 found: ${Python3_FOUND}, pybind11 found: ${pybind11_FOUND})")
  return()
endif()

set(TETMESH_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/tetmesh)
file(GLOB TETMESH_PYTHON_BINDINGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no -flto, which would only reach the few binding objects (the static libraries are
# not LTO objects) and costs a serial LTO link with a warning on every build.
pybind11_add_module(tetmesh_python NO_EXTRAS ${TETMESH_PYTHON_BINDINGS})
set_target_properties(tetmesh_python PROPERTIES
  OUTPUT_NAME _tetmesh
  LIBRARY_OUTPUT_DIRECTORY ${TETMESH_PYTHON_PACKAGE_DIR})
target_include_directories(tetmesh_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tetmesh_python PRIVATE tetmesh)
if(TARGET tetverify)
  target_link_libraries(tetmesh_python PRIVATE tetverify)
  target_compile_definitions(tetmesh_python PRIVATE TETMESH_HAVE_VERIFY)
endif()

# The pure-Python files, copied at configure time (CMake re-runs when one of them changes).
file(GLOB TETMESH_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tetmesh/*.py)
foreach(file ${TETMESH_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${TETMESH_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()
