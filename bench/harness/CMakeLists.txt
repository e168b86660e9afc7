# The benchmark harness: sweep specs, runner, results store, statistics, gate, baselines and
# the SQLite history. It does not link the renderer's frame: configurations render in child
# processes, and setting keys are checked against the registry the caller passes in.
add_library(glint_harness STATIC
  spec.cpp
  results.cpp
  child_process.cpp
  scoring.cpp
  runner.cpp
  statistics.cpp
  gate.cpp
  gate_report.cpp
  benchmark_json.cpp
  baseline.cpp
  merge.cpp
  history.cpp
  ab_gate.cpp)
target_include_directories(glint_harness PUBLIC ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(glint_harness PUBLIC glint_pipeline_settings glint_image glint_core
                      PRIVATE glint_scene glint_reference SQLite::SQLite3 glint_warnings)

# Under the sanitizers GCC 12 reports false -Wmaybe-uninitialized positives inside libstdc++'s
# <regex> automaton (GCC bug 105562); only the files that use <regex> lose the warning, and only
# in that build.
if(GLINT_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(spec.cpp results.cpp runner.cpp
                              PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
