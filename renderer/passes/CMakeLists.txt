# One folder per pass: host code and shaders side by side. A new pass is a folder, one line here
# and one line in pipeline/pass_registry.cpp (passes/README.md).
add_library(glint_passes STATIC)
target_link_libraries(glint_passes PUBLIC glint_gpu glint_shading glint_frame_resources
                      PRIVATE glint_blue_noise glint_specular_albedo glint_image glint_warnings)

# Adds every .cpp and shader (.comp, .vert, .frag) of the folder `name` to glint_passes.
function(glint_add_pass name)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  file(GLOB shaders CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.comp"
       "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.vert" "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.frag")
  target_sources(glint_passes PRIVATE ${sources})
  glint_add_shaders(glint_passes ${shaders})
endfunction()

# Helpers the passes share: rays per pixel, the signal denoiser.
glint_add_pass(common)
glint_add_pass(denoise)

glint_add_pass(accel_update)
glint_add_pass(sky)
glint_add_pass(test_triangle)
glint_add_pass(gbuffer)
glint_add_pass(shadows)
glint_add_pass(ao)
glint_add_pass(lighting)
glint_add_pass(gi)
glint_add_pass(transparency)
glint_add_pass(reflections)
glint_add_pass(taa)
glint_add_pass(tonemap)
glint_add_pass(pathtrace)
