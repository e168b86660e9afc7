# CPU tests of the shared shading code (the C++ build of the very headers the shaders compile).
# Under the sanitisers (kUnderSanitizers, test_materials.hpp) the sampling, albedo and furnace
# tests draw fewer samples and the scene round trip skips the two large scenes.
add_executable(shading_tests
  test_materials.cpp
  sphere_statistics.cpp
  bsdf_properties_test.cpp
  bsdf_sampling_test.cpp
  white_furnace_test.cpp
  material_from_scene_test.cpp
  sampling_test.cpp
  blue_noise_test.cpp
  bake_test.cpp
  specular_albedo_test.cpp)
target_compile_definitions(shading_tests PRIVATE
  GLINT_BLUE_NOISE_64="${PROJECT_SOURCE_DIR}/renderer/shading/blue_noise/blue_noise_64.txt")
target_link_libraries(shading_tests PRIVATE glint_materials glint_blue_noise glint_material_bake glint_specular_albedo
                      GTest::gtest_main
                      glint_warnings)
# ctest runs every test in its own process. glint_scene's dependencies (OpenImageIO and its 260
# shared libraries) are not used here; linking them only where referenced keeps a process start
# under AddressSanitizer at a few tens of milliseconds instead of about a second.
target_link_options(shading_tests PRIVATE LINKER:--as-needed)
gtest_discover_tests(shading_tests PROPERTIES LABELS unit DISCOVERY_MODE PRE_TEST)
add_dependencies(unit_test_binaries shading_tests)
