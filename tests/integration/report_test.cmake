# `glint report`: data and files on synthetic results, and the page in headless Chromium on a
# small rendered sweep. Both run the glint executable, which the unit-only (ASan) build does not
# build, so both carry the label of the executable's tests, gpu. The browser test keeps its screenshot
# at <build>/artifacts/report/report.png and the report it checked at <build>/artifacts/report/report/.
find_package(SQLite3 REQUIRED)
add_executable(report_tests report_test.cpp)
target_link_libraries(report_tests PRIVATE glint_process_test_support glint_report glint_image
                      SQLite::SQLite3 GTest::gtest_main glint_warnings)
add_dependencies(report_tests glint)
gtest_discover_tests(report_tests PROPERTIES LABELS gpu DISCOVERY_MODE PRE_TEST)

find_program(GLINT_CHROMIUM chromium)
find_program(GLINT_NODE node)
if(GLINT_CHROMIUM AND GLINT_NODE)
  add_test(NAME report_browser
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/browser/run_report_browser_test.sh
                   $<TARGET_FILE:glint> ${PROJECT_BINARY_DIR}/artifacts/report)
  set_tests_properties(report_browser PROPERTIES LABELS gpu TIMEOUT 300)
else()
  message(STATUS "chromium or node not found: the report's browser test is not registered (ci/setup.sh installs them)")
endif()
