# Install rules and the CMake package. After `cmake --install build --prefix P`:
#   P/include/tetmesh/...            public headers (compat/tetgen.h among them)
#   P/lib/libtetmesh.a               the core (libtetmesh.so with -DBUILD_SHARED_LIBS=ON)
#   P/bin/tetmesh, tetcheck, tetdiff the programs
#   P/lib/cmake/tetmesh/             tetmeshConfig.cmake: find_package(tetmesh 0.1) gives
#                                    tetmesh::tetmesh and tetmesh::compat (`#include "tetgen.h"`)
#   P/share/doc/tetmesh/copyright    the license
# Included from the root CMakeLists.txt after every target is defined.
include(CMakePackageConfigHelpers)

set(TETMESH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tetmesh)

# `ninja install` (and cpack's preinstall step) must not rebuild the tree: the packaging test runs
# inside ctest, next to tests using the built programs. Build first, then install.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/tetmesh
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT development
        FILES_MATCHING PATTERN "*.h")

# Consumers compile the public headers (string_view, std::function): they need C++17.
target_compile_features(tetmesh PUBLIC cxx_std_17)
set_target_properties(tetmesh_compat PROPERTIES EXPORT_NAME compat)
if(BUILD_SHARED_LIBS)
  set_target_properties(tetmesh PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
endif()
install(TARGETS tetmesh tetmesh_compat
        EXPORT tetmeshTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

set(TETMESH_PROGRAMS tetmesh_cli)
foreach(program tetcheck tetdiff)
  if(TARGET ${program})
    list(APPEND TETMESH_PROGRAMS ${program})
  endif()
endforeach()
if(BUILD_SHARED_LIBS)
  # Installed programs find the shared libtetmesh in ../lib (a static build needs no RPATH).
  file(RELATIVE_PATH TETMESH_BIN_TO_LIB /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
  set_target_properties(${TETMESH_PROGRAMS} PROPERTIES INSTALL_RPATH "$ORIGIN/${TETMESH_BIN_TO_LIB}")
endif()
install(TARGETS ${TETMESH_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# Debian's place for the license (policy 12.5), used by the .deb as well.
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} RENAME copyright
        COMPONENT runtime)

install(EXPORT tetmeshTargets
        NAMESPACE tetmesh::
        FILE tetmeshTargets.cmake
        DESTINATION ${TETMESH_CMAKE_DIR}
        COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tetmeshConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/tetmeshConfig.cmake
                              INSTALL_DESTINATION ${TETMESH_CMAKE_DIR})
# 0.x: a minor version may change the API, so 0.1 accepts 0.1.* only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tetmeshConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tetmeshConfig.cmake ${PROJECT_BINARY_DIR}/tetmeshConfigVersion.cmake
        DESTINATION ${TETMESH_CMAKE_DIR}
        COMPONENT development)
