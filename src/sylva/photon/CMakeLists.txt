add_library(sylva_photon
  tracer.cpp
  compare.cpp
)
target_link_libraries(sylva_photon PUBLIC sylva::radiative PRIVATE sylva_warnings)
add_library(sylva::photon ALIAS sylva_photon)
