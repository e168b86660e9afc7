add_library(glint_image STATIC
  image_io.cpp
  metrics.cpp
  flip.cpp
  welch.cpp
  colormap.cpp
  compare.cpp
  components.cpp)
target_link_libraries(glint_image PUBLIC glint_core glint_shading glint_openimageio
                      nlohmann_json::nlohmann_json
                      PRIVATE TBB::tbb glint_warnings)
# The public headers use C++20 (std::span, <numbers>).
target_compile_features(glint_image PUBLIC cxx_std_20)
