# CPack: `cpack -G DEB` in the build tree makes tetmesh_<version>_<arch>.deb with everything
# cmake/install.cmake installs, under /usr. Included from the root after install.cmake.
set(TETMESH_PACKAGE_MAINTAINER "The tetmesh developers <tetmesh@example.org>"
    CACHE STRING "Maintainer field of the Debian package (Name <email>)")

set(CPACK_PACKAGE_NAME tetmesh)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The tetmesh developers")
set(CPACK_PACKAGE_CONTACT ${TETMESH_PACKAGE_MAINTAINER})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "tetrahedral mesh generator compatible with TetGen 1.4")
set(CPACK_PACKAGE_DESCRIPTION
    "tetmesh is an independent C++17 reimplementation of the TetGen 1.4 tetrahedral mesh
generator: Delaunay tetrahedralizations of point sets and constrained Delaunay
tetrahedralizations of piecewise linear complexes, with TetGen's switches and file formats.
The package holds the programs tetmesh, tetcheck (exact mesh validation) and tetdiff
(cross-check against tetgen), the static library with its headers, TetGen's tetgen.h
API included, and a CMake package: find_package(tetmesh), target tetmesh::tetmesh.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${TETMESH_PACKAGE_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# dpkg-shlibdeps computes Depends from the programs' shared libraries: none for the default
# static programs; libc6, libstdc++6, libgcc-s1, libgmp10, libmpfr6 with TETMESH_STATIC_PROGRAMS=OFF.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# tetdiff runs Debian's tetgen as a process; the headers are used with a C++17 compiler.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "tetgen, g++ | c++-compiler, cmake")

include(CPack)
