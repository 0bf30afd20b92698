# The radiative model every solver and sensor shares: sources, views, the radiative scene (geometry,
# optics, light, porous crowns and the caster that sees them all), the solution type, the solver
# interface, energy budgets, BRF results and per-patch tables.
add_library(sylva_radiative
  illumination.cpp
  view.cpp
  energy.cpp
  radiative_scene.cpp
  solution.cpp
  patch_results.cpp
  sun_check.cpp
  replicates.cpp
)
target_link_libraries(sylva_radiative PUBLIC sylva::crowns sylva::raycast sylva::scene sylva::core PRIVATE sylva_warnings)
add_library(sylva::radiative ALIAS sylva_radiative)
