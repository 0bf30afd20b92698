# Analytic and geometric-optical reference models. The model itself needs only core; the GOMS file reader
# uses the strict YAML reading (input/) and the view sweeps (radiative/view.hpp).
add_library(sylva_models
  goms.cpp
  goms_file.cpp
)
target_link_libraries(sylva_models PUBLIC sylva::core sylva::radiative PRIVATE sylva::input sylva_warnings)
add_library(sylva::models ALIAS sylva_models)
