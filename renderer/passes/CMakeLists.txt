# One folder per pass: host code and shaders side by side. A new pass adds its sources here and
# one entry in pipeline/pass_registry.cpp.
add_library(glint_passes STATIC
  sky/sky_pass.cpp
  test_triangle/test_triangle_pass.cpp
  gbuffer/gbuffer_pass.cpp
  denoise/signal_denoiser.cpp
  shadows/shadows_pass.cpp
  ao/ao_pass.cpp
  lighting/lighting_pass.cpp
  taa/taa_pass.cpp
  tonemap/tonemap_pass.cpp
  pathtrace/pathtrace_pass.cpp)
glint_add_shaders(glint_passes
  sky/sky.comp
  test_triangle/test_triangle.vert
  test_triangle/test_triangle.frag
  gbuffer/gbuffer.vert
  gbuffer/gbuffer.frag
  gbuffer/gbuffer_resolve.comp
  denoise/temporal.comp
  denoise/spatial.comp
  shadows/shadow_map.vert
  shadows/shadow_map.frag
  shadows/shadows_trace.comp
  ao/ao_trace.comp
  lighting/lighting.comp
  taa/taa.comp
  tonemap/tonemap.comp
  pathtrace/pathtrace.comp)
target_link_libraries(glint_passes PUBLIC glint_gpu glint_shading glint_frame_resources
                      PRIVATE glint_warnings)
