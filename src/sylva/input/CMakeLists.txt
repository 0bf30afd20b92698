# Strict reading of YAML input files (keys recorded as they are read, every unread key reported at once).
add_library(sylva_input
  options_input.cpp
  yaml_input.cpp
)
target_link_libraries(sylva_input PUBLIC sylva::core yaml-cpp PRIVATE sylva_warnings)
add_library(sylva::input ALIAS sylva_input)
