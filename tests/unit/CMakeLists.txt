# CPU-only tests (label `unit`, also run under the asan preset).
add_executable(unit_tests
  range_allocator_test.cpp
  settings_test.cpp
  atomic_file_test.cpp
  image_io_test.cpp
  shading_color_test.cpp
  timings_report_test.cpp
  ray_rate_pattern_test.cpp)
target_link_libraries(unit_tests PRIVATE glint_pipeline glint_gpu glint_image GTest::gtest_main
                      glint_warnings)
gtest_discover_tests(unit_tests PROPERTIES LABELS unit DISCOVERY_MODE PRE_TEST)
# Builds every `unit` test executable and nothing else (ci/test.sh --label unit).
add_custom_target(unit_test_binaries DEPENDS unit_tests)

# Tests that run on a Vulkan device, lavapipe in CI (label `gpu`).
add_executable(gpu_tests
  gpu/gpu_test_fixture.cpp
  gpu/context_test.cpp
  gpu/compute_test.cpp
  gpu/raster_test.cpp
  gpu/profiler_test.cpp
  gpu/frame_loop_test.cpp
  gpu/gpu_trace_test.cpp
  gpu/pathtrace_test.cpp
  gpu/hybrid_test.cpp
  gpu/pass_counters_test.cpp
  gpu/pass_graph_test.cpp
  gpu/reflections_test.cpp
  gpu/gi_test.cpp
  gpu/transparency_test.cpp
  gpu/motion_test.cpp
  gpu/punctual_lights_test.cpp
  gpu/sky_visibility_test.cpp
  gpu/hybrid_render.cpp
  gpu/test_pass/copy_pass.cpp)
glint_add_shaders(gpu_tests gpu/pattern.comp gpu/busy.comp gpu/test_pass/copy_target.comp)
target_link_libraries(gpu_tests PRIVATE glint_pipeline glint_reference glint_scene glint_materials
                      GTest::gtest_main glint_warnings)
target_compile_definitions(gpu_tests PRIVATE GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(gpu_tests PROPERTIES LABELS gpu ENVIRONMENT GLINT_VALIDATION=1
                     DISCOVERY_MODE PRE_TEST)
add_subdirectory(scene)
add_subdirectory(accel)
add_subdirectory(image)
add_subdirectory(reference)
add_subdirectory(shading)
add_subdirectory(harness)
