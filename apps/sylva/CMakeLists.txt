add_executable(sylva_cli
  main.cpp
  cmd_run.cpp
  cmd_compare.cpp
  cmd_scene.cpp
  cmd_lsystem.cpp
  cmd_goms.cpp
  cmd_report.cpp
  cmd_options.cpp
  outputs.cpp
)
set_target_properties(sylva_cli PROPERTIES OUTPUT_NAME sylva)
target_link_libraries(sylva_cli PRIVATE sylva::sylva CLI11::CLI11 sylva_warnings)
