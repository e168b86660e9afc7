add_library(glint_accel STATIC world_triangles.cpp bvh.cpp embree_scene.cpp gpu_tracer.cpp
            test_rays.cpp bvh_refit.cpp)
glint_add_shaders(glint_accel trace_rays.comp bvh_refit.comp)
target_link_libraries(glint_accel PUBLIC glint_scene glint_gpu glint_shading embree TBB::tbb
                      PRIVATE glint_warnings)
