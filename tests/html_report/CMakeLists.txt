# tetcheck --html: the page for a passing and a failing mesh, rendered by headless chromium
# (no console messages, the SVG pictures in the DOM, a screenshot in the build tree).
add_test(NAME html_report.tetcheck
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tetcheck_html_test.sh
                 $<TARGET_FILE:tetcheck> $<TARGET_FILE:tetmesh_cli> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/html_report)
set_tests_properties(html_report.tetcheck PROPERTIES LABELS "quick;cli" TIMEOUT 180)
