# Scene model, scene files, glTF import, procedural scenes and content hash (label `unit`).
# The glTF tests read Debian's assimp-testmodels (ci/setup.sh installs it).
add_executable(scene_tests
  builtin_scenes_test.cpp
  content_hash_test.cpp
  motion_test.cpp
  gltf_import_test.cpp
  gltf_lights_test.cpp
  gltf_material_test.cpp
  scene_file_test.cpp
  shapes_test.cpp)
target_compile_definitions(scene_tests PRIVATE GLINT_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(scene_tests PRIVATE glint_scene GTest::gtest_main glint_warnings)
gtest_discover_tests(scene_tests PROPERTIES LABELS unit DISCOVERY_MODE PRE_TEST)
add_dependencies(unit_test_binaries scene_tests)
