# The experiment layer (experiment.hpp): spec/ what a file says, assembly/ the world built from it, run/
# solving, sensing and sweeps, output/ the files of a run folder.
add_library(sylva_experiment
  experiment.cpp
  spec/spec.cpp
  spec/settings.cpp
  spec/option_tables.cpp
  spec/spectra_input.cpp
  spec/outputs.cpp
  assembly/world.cpp
  assembly/scene_file.cpp
  assembly/crowns_file.cpp
  assembly/placement_input.cpp
  assembly/structure_report.cpp
  run/run.cpp
  run/solvers.cpp
  run/sweep.cpp
  run/sweep_plan.cpp
  run/sweep_record.cpp
  run/estimate.cpp
  run/compare.cpp
  output/netcdf_dataset.cpp
  output/netcdf_output.cpp
  output/lut_netcdf.cpp
  output/plot.cpp
  output/plots.cpp
  output/run_record.cpp
  output/tables.cpp
  output/writers.cpp
)
target_link_libraries(sylva_experiment PUBLIC sylva::scene sylva::radiosity sylva::sensors sylva::photon sylva::plants sylva::crowns sylva::input sylva::formats
                      PRIVATE PkgConfig::CAIRO PkgConfig::NETCDF nlohmann_json::nlohmann_json sylva_warnings)
add_dependencies(sylva_experiment sylva_version_info)
add_library(sylva::experiment ALIAS sylva_experiment)
