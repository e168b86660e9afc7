# End-to-end tests of the `glint` executable: exit codes, messages, files written. Label `gpu`:
# rendering needs a Vulkan device (lavapipe in CI).
# Running the executable from a test (glint_process.hpp).
add_library(glint_process_test_support STATIC glint_process.cpp)
target_compile_definitions(glint_process_test_support PRIVATE GLINT_EXECUTABLE="$<TARGET_FILE:glint>")
target_include_directories(glint_process_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_process_test_support PUBLIC GTest::gtest PRIVATE glint_warnings)

add_executable(cli_tests cli_test.cpp)
target_compile_definitions(cli_tests PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(cli_tests PRIVATE glint_process_test_support glint_image GTest::gtest_main
                      glint_warnings)
add_dependencies(cli_tests glint)
gtest_discover_tests(cli_tests PROPERTIES LABELS gpu DISCOVERY_MODE PRE_TEST)
include(report_test.cmake)
# The harness subcommands end to end on tiny sweeps (bench/harness).
add_executable(harness_cli_tests harness_test.cpp)
target_compile_definitions(harness_cli_tests PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(harness_cli_tests PRIVATE glint_process_test_support glint_image
                      GTest::gtest_main glint_warnings)
add_dependencies(harness_cli_tests glint)
gtest_discover_tests(harness_cli_tests PROPERTIES LABELS gpu DISCOVERY_MODE PRE_TEST)
