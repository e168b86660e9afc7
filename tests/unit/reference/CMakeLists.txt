add_executable(reference_tests closed_form_test.cpp determinism_test.cpp reference_store_test.cpp
               committed_references_test.cpp noise_floor_test.cpp welch_control_test.cpp)
target_compile_definitions(reference_tests PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(reference_tests PRIVATE glint_reference glint_scene GTest::gtest_main
                      glint_warnings)
gtest_discover_tests(reference_tests PROPERTIES LABELS unit DISCOVERY_MODE PRE_TEST)
add_dependencies(unit_test_binaries reference_tests)
