# Settings are a separate library so passes can depend on them without depending on the frame.
add_library(glint_pipeline_settings STATIC settings.cpp)
target_link_libraries(glint_pipeline_settings PUBLIC glint_core PRIVATE glint_warnings)

# The scene in GPU buffers, shared by the passes that trace rays.
add_library(glint_gpu_scene STATIC gpu_scene.cpp)
target_link_libraries(glint_gpu_scene PUBLIC glint_accel glint_scene_data glint_gpu PRIVATE glint_warnings)

# What passes share while recording (pass.hpp): declared targets, frame constants, bindings,
# compute stages, pixel lists.
add_library(glint_frame_resources STATIC frame_resources.cpp frame_targets.cpp pass_io.cpp
                                         compute_stage.cpp pixel_list.cpp)
target_link_libraries(glint_frame_resources PUBLIC glint_gpu_scene glint_pipeline_settings
                      glint_image PRIVATE glint_warnings)

add_library(glint_pipeline STATIC frame_loop.cpp pass_counters.cpp pass_registry.cpp
                                  timings_report.cpp)
target_link_libraries(glint_pipeline PUBLIC glint_passes glint_gpu_scene glint_gpu glint_image
                      glint_pipeline_settings PRIVATE glint_warnings)
# Test hooks that validate the regression gate (GLINT_INJECT_WORK, GLINT_INJECT_BIAS).
target_sources(glint_pipeline PRIVATE injection.cpp)
glint_add_shaders(glint_pipeline injection_spin.comp)
