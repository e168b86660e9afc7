add_executable(reference_tests closed_form_test.cpp determinism_test.cpp reference_store_test.cpp
               committed_references_test.cpp noise_floor_test.cpp
               path_components_test.cpp surface_textures_test.cpp)
target_compile_definitions(reference_tests PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(reference_tests PRIVATE glint_reference glint_scene GTest::gtest_main
                      glint_warnings)
gtest_discover_tests(reference_tests PROPERTIES LABELS unit DISCOVERY_MODE PRE_TEST)
add_dependencies(unit_test_binaries reference_tests)

# Statistical checks against independent renders (label `validation`): tens of millions of
# path-traced samples, a minute under the sanitizers for code the unit tests already cover there,
# so only the release suite runs them.
add_executable(reference_validation_tests welch_control_test.cpp noise_floor_validation_test.cpp)
target_link_libraries(reference_validation_tests PRIVATE glint_reference glint_scene
                      GTest::gtest_main glint_warnings)
gtest_discover_tests(reference_validation_tests PROPERTIES LABELS validation
                     DISCOVERY_MODE PRE_TEST)
