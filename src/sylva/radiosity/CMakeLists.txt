add_library(sylva_radiosity
  illumination.cpp
  form_factors.cpp
  sunlit.cpp
  solver.cpp
  dense.cpp
  patch_results.cpp
)
target_link_libraries(sylva_radiosity PUBLIC sylva::raycast PRIVATE sylva_warnings)
add_library(sylva::radiosity ALIAS sylva_radiosity)
