add_library(sylva_raycast
  ray_caster.cpp
  embree/embree_caster.cpp
)
target_link_libraries(sylva_raycast PUBLIC sylva::scene PRIVATE embree sylva_warnings)
add_library(sylva::raycast ALIAS sylva_raycast)
