# The scene model, JSON scene files, glTF import, the built-in procedural scenes, content hash.
# GLOBAL: tests/fuzz builds an instrumented copy of this library with the same dependencies.
find_package(TinyGLTF CONFIG REQUIRED GLOBAL)

add_library(glint_scene STATIC
  scene.cpp
  motion.cpp
  assembly.cpp
  content_hash.cpp
  json_reader.cpp
  loader.cpp
  materials.cpp
  mesh_tools.cpp
  shapes.cpp
  source_file.cpp
  scene_file.cpp
  scene_writer.cpp
  texture_gen.cpp
  gltf_accessor.cpp
  gltf_animation.cpp
  gltf_convert.cpp
  gltf_image.cpp
  gltf_lights.cpp
  gltf_uv_mapping.cpp
  gltf_import.cpp
  gltf_schema.cpp
  gltf1_upgrade.cpp
  cornell.cpp
  picapica.cpp
  shiny.cpp
  glass.cpp)
target_link_libraries(glint_scene PUBLIC glint_core glm::glm nlohmann_json::nlohmann_json
                      PRIVATE glint_image TinyGLTF::TinyGLTF glint_warnings)
