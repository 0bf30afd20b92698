add_library(sylva_sensors
  radiance.cpp
  brf.cpp
  image.cpp
  scene_picture.cpp
)
target_link_libraries(sylva_sensors PUBLIC sylva::radiative PRIVATE PkgConfig::CAIRO sylva_warnings)
add_library(sylva::sensors ALIAS sylva_sensors)
