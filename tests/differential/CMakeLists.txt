# Differential tests: tetmesh against Debian's tetgen and CGAL through tetdiff (docs/cross-check.md).
#   differential.manifest      every corpora/manifest.tsv run, expectations from the manifest
#   differential.broken_output tetdiff catches a corrupted tetgen or tetmesh output
#   differential.plc           -p: bar2.poly agrees; a lost tet or a moved region attribute is blamed
# The full tier (large inputs, ../shared/corpora) is tools/full_tier, not a ctest.
find_program(TETGEN_PROGRAM tetgen)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
if(NOT TETGEN_PROGRAM)
  message(WARNING "tetgen not found: the differential tests will fail until it is installed (tools/setup)")
endif()

add_test(NAME differential.manifest
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/manifest_tier.py
                 $<TARGET_FILE:tetdiff> ${CMAKE_SOURCE_DIR})
add_test(NAME differential.broken_output
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/broken_output_test.sh
                 $<TARGET_FILE:tetdiff> $<TARGET_FILE:tetmesh_cli> ${CMAKE_SOURCE_DIR})
add_test(NAME differential.plc
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plc_test.sh
                 $<TARGET_FILE:tetdiff> $<TARGET_FILE:tetmesh_cli> ${CMAKE_SOURCE_DIR})
set_tests_properties(differential.manifest differential.broken_output differential.plc
                     PROPERTIES LABELS "quick;differential" TIMEOUT 300)
