add_library(sylva_radiosity
  form_factors.cpp
  memory.cpp
  partition.cpp
  sunlit.cpp
  setup.cpp
  solver.cpp
  replicates.cpp
  dense.cpp
)
target_link_libraries(sylva_radiosity PUBLIC sylva::radiative PRIVATE sylva_warnings)
add_library(sylva::radiosity ALIAS sylva_radiosity)
