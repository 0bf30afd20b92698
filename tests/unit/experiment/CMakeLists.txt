sylva_test(experiment_test experiment_test.cpp compare_test.cpp reliability_test.cpp outputs_test.cpp spectra_input_test.cpp)
sylva_test(plant_scene_test plant_scene_test.cpp)
sylva_test(real_world_test real_world_test.cpp)
sylva_test(netcdf_output_test netcdf_output_test.cpp)
target_link_libraries(netcdf_output_test PRIVATE PkgConfig::NETCDF)  # reads brf.nc back through the C API
sylva_test(sweep_test sweep_test.cpp option_tables_test.cpp)
sylva_test(lut_test lut_test.cpp)
target_link_libraries(lut_test PRIVATE PkgConfig::NETCDF)  # reads lut.nc back through the C API
