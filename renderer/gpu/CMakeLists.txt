add_library(glint_gpu STATIC context.cpp memory.cpp range_allocator.cpp resources.cpp pipelines.cpp
            profiler.cpp)
target_link_libraries(glint_gpu PUBLIC glint_core Vulkan::Vulkan PRIVATE glint_warnings)
target_precompile_headers(glint_gpu PRIVATE vulkan.hpp)
