add_subdirectory(micro)
add_subdirectory(harness/report)
