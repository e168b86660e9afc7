add_library(glint_core STATIC atomic_file.cpp host_cpu.cpp progress.cpp quantile.cpp ${GLINT_VERSION_CPP})
add_dependencies(glint_core glint_version_stamp)
target_include_directories(glint_core PUBLIC ${PROJECT_SOURCE_DIR}/renderer)
target_link_libraries(glint_core PUBLIC nlohmann_json::nlohmann_json PRIVATE glint_warnings)
