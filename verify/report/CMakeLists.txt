# tetreport: the HTML page of tetcheck --html (inline SVG pictures of the cut and histograms).
# No CGAL here: it reads CheckResults and the mesh, and measures tets in floating point.
file(GLOB TETREPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tetreport STATIC ${TETREPORT_SOURCES})
target_include_directories(tetreport
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(tetreport PUBLIC tetmesh tetverify)
