# pytest files of the Python module (python/), one ctest entry per file. They run whether or not
# the module was built: a missing module, numpy, meshio or pytest fails them (never a skip).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(TETMESH_TEST_PYTHON /usr/bin/python3)  # Debian's, with numpy, pytest and meshio
elseif(DEFINED Python3_EXECUTABLE)
  set(TETMESH_TEST_PYTHON ${Python3_EXECUTABLE})
else()
  set(TETMESH_TEST_PYTHON python3)
endif()
file(GLOB python_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(case ${python_cases})
  get_filename_component(name ${case} NAME_WE)
  # -p no:cacheprovider and no bytecode: nothing is written into the source tree. Each file has
  # its own temporary folder: helpers running pytest at once share /tmp/pytest-of-<user>.
  add_test(NAME python.${name}
           COMMAND ${TETMESH_TEST_PYTHON} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/${name}.tmp ${case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES
    LABELS "quick;python" TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR};TETMESH_PYTHON_DIR=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;TETMESH=$<TARGET_FILE:tetmesh_cli>;TETMESH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endforeach()
