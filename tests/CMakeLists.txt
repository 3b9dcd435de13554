# Test layout (mirrors src/):
#   tests/unit/<subject>/*_test.cpp   -> one GoogleTest binary `unit_<subject>`, core only
#   tests/exact/<subject>/*_test.cpp  -> one binary `exact_<subject>`, may include CGAL (slow to compile)
#   tests/cli/                        -> shell-driven tests of the built programs
#   tests/python/test_*.py            -> pytest files (the Python module; the programs' VTK/gmsh output), one ctest entry each
#   tests/fuzz/fuzz_<reader>.cpp      -> libFuzzer targets (TETMESH_FUZZ=ON, clang)
find_package(GTest REQUIRED)
include(GoogleTest)

set(TETMESH_TEST_DATA ${CMAKE_SOURCE_DIR}/tests/data)

function(tetmesh_test_binaries kind)
  file(GLOB subjects LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
  foreach(dir ${subjects})
    if(NOT IS_DIRECTORY ${dir})
      continue()
    endif()
    get_filename_component(subject ${dir} NAME)
    if(TETMESH_TEST_SUBJECTS AND NOT subject IN_LIST TETMESH_TEST_SUBJECTS)
      continue()
    endif()
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(NOT sources)
      continue()
    endif()
    set(target ${kind}_${subject})
    add_executable(${target} ${sources})
    target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${target} PRIVATE tetmesh GTest::gtest_main ${ARGN})
    if(subject STREQUAL "compat")
      target_link_libraries(${target} PRIVATE tetmesh_compat)
    endif()
    if(subject STREQUAL "cli" OR subject STREQUAL "corpora")
      target_link_libraries(${target} PRIVATE tetmesh_cli_lib)
    endif()
    if(subject STREQUAL "verify")
      target_link_libraries(${target} PRIVATE tetverify tetreport)
      add_dependencies(${target} tetcheck)
    endif()
    target_compile_definitions(${target} PRIVATE
      TETMESH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      TETMESH_BINARY_DIR="${CMAKE_BINARY_DIR}")
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "quick;${kind}")
  endforeach()
endfunction()

if(TETMESH_TSAN)
  # ThreadSanitizer build (tools/tsan): the core and the reentrancy test only, no CGAL.
  set(TETMESH_TEST_SUBJECTS reentrancy)
  tetmesh_test_binaries(unit)
elseif(NOT TETMESH_FUZZ)
  tetmesh_test_binaries(unit)
  if(TETMESH_VERIFY)
    find_package(CGAL REQUIRED)
    tetmesh_test_binaries(exact CGAL::CGAL)
  endif()
  add_subdirectory(cli)
  if(NOT TETMESH_SANITIZE)  # the module is not built with sanitizers (python/CMakeLists.txt)
    add_subdirectory(python)
  endif()
  if(NOT TETMESH_SANITIZE)  # consumers of an ASan-built libtetmesh.a would need -fsanitize too
    add_subdirectory(install)
  endif()
  if(TETMESH_VERIFY)
    add_subdirectory(bench)
    add_subdirectory(differential)
    add_subdirectory(html_report)
  endif()
endif()

if(TETMESH_FUZZ)
  add_subdirectory(fuzz)
endif()

if(TARGET unit_reentrancy)
  # The decimal-comma locale CommaLocale.* loads through LOCPATH, compiled once with localedef
  # (its sources come with Debian's `locales`, which tools/setup installs).
  set(locale_dir ${CMAKE_BINARY_DIR}/tests/locales)
  add_custom_command(OUTPUT ${locale_dir}/de_DE.UTF-8/LC_NUMERIC
    COMMAND ${CMAKE_COMMAND} -E make_directory ${locale_dir}
    COMMAND localedef -i de_DE -f UTF-8 ${locale_dir}/de_DE.UTF-8
    COMMENT "Compiling the de_DE.UTF-8 locale for the CommaLocale tests")
  add_custom_target(tetmesh_comma_locale DEPENDS ${locale_dir}/de_DE.UTF-8/LC_NUMERIC)
  add_dependencies(unit_reentrancy tetmesh_comma_locale)
endif()
