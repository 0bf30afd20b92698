add_library(sylva_scene
  scene.cpp
  optics.cpp
  mesh_io.cpp
  ground.cpp
  random_canopy.cpp
  leaf_cloud.cpp
  patch_values.cpp
  lad.cpp
  elements.cpp
)
target_link_libraries(sylva_scene PUBLIC sylva::core PRIVATE sylva_warnings)
add_library(sylva::scene ALIAS sylva_scene)
