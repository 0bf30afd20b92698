add_library(sylva_experiment
  scene_file.cpp
  crowns_file.cpp
  placement_input.cpp
  experiment.cpp
  option_tables.cpp
  spectra_input.cpp
  plot.cpp
  run.cpp
  netcdf_output.cpp
  compare.cpp
  estimate.cpp
  sweep.cpp
  structure_report.cpp
  outputs.cpp
)
target_link_libraries(sylva_experiment PUBLIC sylva::scene sylva::radiosity sylva::sensors sylva::photon sylva::plants sylva::crowns sylva::input sylva::formats
                      PRIVATE PkgConfig::CAIRO PkgConfig::NETCDF nlohmann_json::nlohmann_json sylva_warnings)
add_dependencies(sylva_experiment sylva_version_info)
add_library(sylva::experiment ALIAS sylva_experiment)
