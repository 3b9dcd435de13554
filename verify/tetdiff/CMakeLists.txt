# tetdiff: cross-check of tetmesh against a reference tetgen and CGAL (docs/cross-check.md).
# Links the CLI's input reader (so inputs are read exactly as tetmesh reads them) and tetverify;
# CGAL only for exact_volume.cpp (exact PLC volumes).
find_package(CGAL REQUIRED)
file(GLOB TETDIFF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tetdiff ${TETDIFF_SOURCES})
tetmesh_static_program(tetdiff)
target_link_libraries(tetdiff PRIVATE tetmesh_cli_lib tetverify CGAL::CGAL)
# tetdiff runs the tetmesh next to it by default.
add_dependencies(tetdiff tetmesh_cli)
