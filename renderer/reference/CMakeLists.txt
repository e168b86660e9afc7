add_library(glint_reference STATIC render_scene.cpp path_tracer.cpp noise_floor.cpp reference_store.cpp
            make_reference.cpp)
target_link_libraries(glint_reference PUBLIC glint_scene_data glint_image TBB::tbb
                      PRIVATE glint_warnings)
