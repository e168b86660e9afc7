cmake_minimum_required(VERSION 3.25)
project(glint VERSION 0.1.0 DESCRIPTION "Hybrid real-time renderer and benchmark harness" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Every translation unit, of libraries and executables alike, is compiled position-independent
# with -fPIC: the executables share the libraries' precompiled Vulkan-Hpp
# (cmake/PrecompiledHeaders.cmake), which GCC accepts only under the same code generation flags
# (-fPIE, CMake's choice for executables, would not match).
add_compile_options(-fPIC)

option(GLINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLINT_WERROR "Treat compiler warnings as errors" ON)

# Warnings apply to glint's own targets only (link glint_warnings), never to system headers.
add_library(glint_warnings INTERFACE)
target_compile_options(glint_warnings INTERFACE -Wall -Wextra $<$<BOOL:${GLINT_WERROR}>:-Werror>
  # Designated initialisers leave members at their defaults on purpose.
  -Wno-missing-field-initializers
  # GCC 12 reports false -Wrestrict positives inside libstdc++ string concatenation at -O3
  # (GCC bug 105651); the warning stays on for other compilers.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)

if(GLINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Vulkan 1.3 REQUIRED)
# Debian's OpenImageIO CMake package names /usr/include/opencv4 (an optional dependency that is
# not installed), so the library is found directly instead.
find_path(OIIO_INCLUDE_DIR OpenImageIO/imageio.h REQUIRED)
find_library(OIIO_LIBRARY OpenImageIO REQUIRED)
find_library(OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
add_library(glint_openimageio INTERFACE)
target_include_directories(glint_openimageio SYSTEM INTERFACE ${OIIO_INCLUDE_DIR})
target_link_libraries(glint_openimageio INTERFACE ${OIIO_LIBRARY} ${OIIO_UTIL_LIBRARY})
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(embree 3 REQUIRED)
find_package(SQLite3 REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

include(cmake/Shaders.cmake)
include(cmake/Version.cmake)
include(cmake/PrecompiledHeaders.cmake)

enable_testing()

add_subdirectory(renderer)
add_subdirectory(bench)
add_subdirectory(tests)
glint_reuse_vulkan_precompiled_header("${PROJECT_SOURCE_DIR}")
