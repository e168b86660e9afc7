add_subdirectory(micro)
add_subdirectory(harness)
add_subdirectory(harness/report)
