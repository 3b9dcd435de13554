# A TetGen 1.4 program built against the installed tetmesh::compat (built by consumers_test.sh):
# the manual's tetcall.cxx as printed there, and a check that runs it.
cmake_minimum_required(VERSION 3.16)
project(tetmesh_compat_consumer LANGUAGES CXX)

find_package(tetmesh 0.1 REQUIRED)

# The manual's program, unchanged: `#include "tetgen.h"` must resolve through the target.
add_executable(tetcall tetcall.cxx)
target_link_libraries(tetcall PRIVATE tetmesh::compat)

# The same source with its main renamed, called by the check (which then inspects the files).
add_library(tetcall_renamed OBJECT tetcall.cxx)
target_compile_definitions(tetcall_renamed PRIVATE main=tetcall_main)
target_link_libraries(tetcall_renamed PRIVATE tetmesh::compat)
add_executable(tetcall_check tetcall_check.cpp $<TARGET_OBJECTS:tetcall_renamed>)
target_link_libraries(tetcall_check PRIVATE tetmesh::compat)
