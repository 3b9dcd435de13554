# tetverify: checks of tetrahedral meshes on CGAL's exact kernels, and the tetcheck program.
# Public headers (include/tetverify) include no CGAL, so programs can link tetverify without
# compiling CGAL; CGAL is confined to the few src/cgal_*.cpp translation units.
find_package(CGAL REQUIRED)
tetmesh_static_alternatives(CGAL::CGAL)  # static GMP and MPFR for static programs

file(GLOB TETVERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tetverify STATIC ${TETVERIFY_SOURCES})
target_include_directories(tetverify
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
  # plc/facet_plane.h: the -T flatness rule, shared with the mesher (cgal_facet_region.cpp).
  ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(tetverify PUBLIC tetmesh PRIVATE CGAL::CGAL)
# The Python module links it into a shared object.
set_target_properties(tetverify PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(report)
add_executable(tetcheck ${CMAKE_CURRENT_SOURCE_DIR}/tetcheck_main.cpp)
tetmesh_static_program(tetcheck)
target_link_libraries(tetcheck PRIVATE tetverify tetreport)
add_subdirectory(tetdiff)
