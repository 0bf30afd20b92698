# Analytic and geometric-optical reference models. The model itself needs only core; the GOMS file reader
# uses the strict YAML reading (input/) and the sensors' view sweeps.
add_library(sylva_models
  goms.cpp
  goms_file.cpp
)
target_link_libraries(sylva_models PUBLIC sylva::core sylva::sensors PRIVATE sylva::input sylva_warnings)
add_library(sylva::models ALIAS sylva_models)
