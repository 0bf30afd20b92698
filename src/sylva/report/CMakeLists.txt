# The report of a run folder (docs/report.md). It reads the folder's files only: no solver here.
set(SYLVA_THREE_JS_DIR "/usr/share/javascript/three" CACHE PATH
    "Debian libjs-three's folder, read when a report is written (three.min.js, examples/js/controls/OrbitControls.js)")

set(report_assets ${CMAKE_CURRENT_SOURCE_DIR}/report.js ${CMAKE_CURRENT_SOURCE_DIR}/report.css)
set(report_assets_header ${PROJECT_BINARY_DIR}/generated/sylva/report/assets.hpp)
add_custom_command(OUTPUT ${report_assets_header}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${report_assets_header} -DJS=${CMAKE_CURRENT_SOURCE_DIR}/report.js
          -DCSS=${CMAKE_CURRENT_SOURCE_DIR}/report.css -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${report_assets} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the report's script and style sheet" VERBATIM)

add_library(sylva_report
  base64.cpp
  csv_table.cpp
  ply_reader.cpp
  scene_view.cpp
  sweep_folder.cpp
  sweep_page.cpp
  run_folder.cpp
  report.cpp
  ${report_assets_header}
)
target_compile_definitions(sylva_report PRIVATE SYLVA_THREE_JS_DIR="${SYLVA_THREE_JS_DIR}")
target_link_libraries(sylva_report PUBLIC sylva::core sylva::formats PRIVATE nlohmann_json::nlohmann_json fmt::fmt sylva_warnings)
add_dependencies(sylva_report sylva_version_info)
add_library(sylva::report ALIAS sylva_report)
