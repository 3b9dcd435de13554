# A project using the installed tetmesh the way docs/install.md says (built by consumers_test.sh).
cmake_minimum_required(VERSION 3.16)
project(tetmesh_consumer LANGUAGES CXX)

find_package(tetmesh 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tetmesh::tetmesh)
# The package's version, to compare with the library's own TETMESH_VERSION.
target_compile_definitions(consumer PRIVATE PACKAGE_VERSION="${tetmesh_VERSION}")
