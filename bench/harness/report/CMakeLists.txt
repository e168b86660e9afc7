# glint_report: `glint report`, a static HTML report over glint-results-1 folders.
# Chart.js comes from Debian's libjs-chart.js at build time and is embedded with its licence.
find_file(GLINT_CHARTJS chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH REQUIRED)
find_file(GLINT_CHARTJS_LICENSE copyright PATHS /usr/share/doc/libjs-chart.js NO_DEFAULT_PATH
          REQUIRED)
find_package(SQLite3 REQUIRED)

set(assets
  "index.html=${CMAKE_CURRENT_SOURCE_DIR}/assets/index.html"
  "report.js=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.js"
  "report.css=${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css"
  "lib/chart.min.js=${GLINT_CHARTJS}"
  "lib/LICENSE.chart.js.txt=${GLINT_CHARTJS_LICENSE}")
set(asset_files)
foreach(entry IN LISTS assets)
  string(REGEX REPLACE "^[^=]*=" "" path "${entry}")
  list(APPEND asset_files "${path}")
endforeach()
set(embedded "${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp")
string(REPLACE ";" "|" assets_argument "${assets}")
add_custom_command(
  OUTPUT "${embedded}"
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} "-DINPUTS=${assets_argument}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${asset_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding report assets"
  VERBATIM)

add_library(glint_report STATIC report.cpp history.cpp pareto.cpp "${embedded}")
target_include_directories(glint_report PUBLIC "${PROJECT_SOURCE_DIR}/bench/harness")
target_link_libraries(glint_report PUBLIC glint_image nlohmann_json::nlohmann_json
                      PRIVATE glint_harness SQLite::SQLite3 glint_warnings)
