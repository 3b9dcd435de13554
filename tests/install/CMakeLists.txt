# Installation tests (docs/install.md): the installed CMake package serves consumer projects
# (consumers_test.sh) and the Debian package holds working programs (deb_test.sh). Both read
# the build tree, so they run after the build and one at a time (install_manifest.txt).
set(installed_programs tetmesh)
foreach(program tetcheck tetdiff)
  if(TARGET ${program})
    list(APPEND installed_programs ${program})
  endif()
endforeach()
set(install_args ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_CXX_COMPILER} ${CMAKE_GENERATOR}
    ${CMAKE_INSTALL_LIBDIR} ${PROJECT_VERSION})
add_test(NAME install.consumers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumers_test.sh ${install_args} ${installed_programs})
add_test(NAME install.deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${install_args} ${installed_programs})
set_tests_properties(install.consumers install.deb PROPERTIES
  LABELS "install" TIMEOUT 300 RESOURCE_LOCK tetmesh_install_tree)
