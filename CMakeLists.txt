cmake_minimum_required(VERSION 3.25)
project(tetmesh VERSION 0.1.0 LANGUAGES CXX)

# Everything the core needs is the C++17 standard library; CGAL stays in verify/ and tests.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
include(GNUInstallDirs)

option(TETMESH_TESTS "Build the test suite" ON)
option(TETMESH_VERIFY "Build the CGAL-based verification layer" ON)
option(TETMESH_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(TETMESH_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(TETMESH_TSAN "Build with ThreadSanitizer: the core and the reentrancy test (tools/tsan)" OFF)

if(TETMESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TETMESH_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(TETMESH_FUZZ)
  # Instrument the whole library for coverage; each fuzz target links the libFuzzer driver.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)

# The core library: every .cpp under src/ except the command-line programs.
file(GLOB_RECURSE TETMESH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER TETMESH_CORE_SOURCES EXCLUDE REGEX "/src/cli/")
# Static unless -DBUILD_SHARED_LIBS=ON.
add_library(tetmesh ${TETMESH_CORE_SOURCES})
# Position-independent so the Python module (a shared object) can link the static library.
set_target_properties(tetmesh PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(tetmesh
  PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(tetmesh PUBLIC TETMESH_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(tetmesh PUBLIC Threads::Threads)

# TetGen-compatible API: `#include "tetgen.h"` resolves to our compat header.
add_library(tetmesh_compat INTERFACE)
target_include_directories(tetmesh_compat INTERFACE
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include/tetmesh/compat>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tetmesh/compat>)
target_link_libraries(tetmesh_compat INTERFACE tetmesh)

# The command line: its logic (file naming, reading, writing) is a library so tests can use it.
file(GLOB TETMESH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
list(FILTER TETMESH_CLI_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(tetmesh_cli_lib STATIC ${TETMESH_CLI_SOURCES})
target_include_directories(tetmesh_cli_lib PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(tetmesh_cli_lib PUBLIC tetmesh)
include(${CMAKE_SOURCE_DIR}/cmake/static_programs.cmake)
add_executable(tetmesh_cli ${CMAKE_SOURCE_DIR}/src/cli/main.cpp)
set_target_properties(tetmesh_cli PROPERTIES OUTPUT_NAME tetmesh)
target_link_libraries(tetmesh_cli PRIVATE tetmesh_cli_lib)
tetmesh_static_program(tetmesh_cli)

if(TETMESH_VERIFY AND EXISTS ${CMAKE_SOURCE_DIR}/verify/CMakeLists.txt)
  add_subdirectory(verify)
  # tetmesh -C/-CC adds the independent CGAL verification (its headers include no CGAL).
  target_link_libraries(tetmesh_cli_lib PUBLIC tetverify)
  target_compile_definitions(tetmesh_cli_lib PRIVATE TETMESH_HAVE_VERIFY)
endif()

# The Python module `import tetmesh` (python/), when Python 3 and pybind11 are found there.
add_subdirectory(python)

if(TETMESH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation (headers, libtetmesh, programs, CMake package) and the Debian package.
include(cmake/install.cmake)
include(cmake/package.cmake)
