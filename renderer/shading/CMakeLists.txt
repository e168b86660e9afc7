# Code shared by GLSL shaders and C++ (see prelude.glsl). Every header here is compiled both ways
# in the build: as C++ by the unit tests that include it, and as GLSL through a generated
# compute-shader wrapper, so a construct that only one of the two compilers accepts fails early.
# Headers that read scene data through their includer's macros are compiled by the shaders that
# include them instead: bvh_traversal.glsl by accel/trace_rays.comp; texture, surface, lights and
# path_tracer.glsl by passes/pathtrace/pathtrace.comp; specular_albedo.glsl by
# passes/reflections/reflections_resolve.comp.
set(GLINT_SHADING_HEADERS prelude.glsl color.glsl sky.glsl ray.glsl bvh_layout.glsl
    sampling.glsl fresnel.glsl microfacet.glsl dielectric_bsdf.glsl material_layout.glsl
    material_layers.glsl material.glsl scene_layout.glsl scene_features.glsl camera.glsl tonemap.glsl)

add_library(glint_shading INTERFACE)
target_include_directories(glint_shading INTERFACE ${PROJECT_SOURCE_DIR}/renderer)
target_link_libraries(glint_shading INTERFACE glm::glm)

set(check_outputs)
foreach(header IN LISTS GLINT_SHADING_HEADERS)
  set(wrapper "${PROJECT_BINARY_DIR}/shading_check/${header}.comp")
  file(CONFIGURE OUTPUT "${wrapper}" CONTENT
       "#version 460\n#extension GL_GOOGLE_include_directive : require\n#include \"shading/${header}\"\nlayout(local_size_x = 1) in;\nvoid main() {}\n")
  set(spirv "${wrapper}.spv")
  add_custom_command(
    OUTPUT "${spirv}"
    COMMAND "${GLSLANG_VALIDATOR}" --target-env vulkan1.3 --quiet -I${PROJECT_SOURCE_DIR}/renderer
            --depfile "${spirv}.d" -o "${spirv}" "${wrapper}"
    DEPENDS "${wrapper}" "${CMAKE_CURRENT_SOURCE_DIR}/${header}"
    DEPFILE "${spirv}.d"
    COMMENT "Checking shading/${header} as GLSL"
    VERBATIM)
  list(APPEND check_outputs "${spirv}")
endforeach()
add_custom_target(glint_shading_glsl_check ALL DEPENDS ${check_outputs})

# The scene model -> packed shading::Material conversion (C++ only).
add_library(glint_materials STATIC material_from_scene.cpp)
target_link_libraries(glint_materials PUBLIC glint_shading glint_scene glint_core
                      PRIVATE glint_warnings)

# The shared integrator's scene data (scene_data.hpp), built from the scene model.
add_library(glint_scene_data STATIC scene_data.cpp)
target_link_libraries(glint_scene_data PUBLIC glint_materials glint_accel PRIVATE glint_warnings)

# Void-and-cluster blue-noise tiles and their text format (`glint blue-noise` writes them).
# The committed 64 x 64 tile is compiled in (storedBlueNoise) for the passes that sample it.
set(blue_noise_tile ${CMAKE_CURRENT_SOURCE_DIR}/blue_noise/blue_noise_64.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${blue_noise_tile})
file(READ ${blue_noise_tile} GLINT_BLUE_NOISE_TEXT)
configure_file(blue_noise/stored_blue_noise.cpp.in stored_blue_noise.cpp @ONLY)
add_library(glint_blue_noise STATIC blue_noise/void_and_cluster.cpp blue_noise/blue_noise_file.cpp
                                    ${CMAKE_CURRENT_BINARY_DIR}/stored_blue_noise.cpp)
target_link_libraries(glint_blue_noise PUBLIC glint_shading glint_core PRIVATE glint_warnings)
add_subdirectory(bake)

# The split-sum table of specular_albedo.glsl (the reflections' specular albedo).
add_library(glint_specular_albedo STATIC specular_albedo_table.cpp)
target_link_libraries(glint_specular_albedo PUBLIC glint_shading PRIVATE glint_warnings)
