# The benchmark harness's logic without a GPU: specs, sharding, statistics, gate verdicts,
# merge, baselines and the SQLite history (label `unit`).
add_executable(harness_tests
  spec_test.cpp
  statistics_test.cpp
  gate_test.cpp
  results_test.cpp
  history_test.cpp)
target_link_libraries(harness_tests PRIVATE glint_harness GTest::gtest_main glint_warnings)
gtest_discover_tests(harness_tests PROPERTIES LABELS unit DISCOVERY_MODE PRE_TEST)
add_dependencies(unit_test_binaries harness_tests)
