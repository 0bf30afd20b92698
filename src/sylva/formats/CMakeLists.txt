# The files of a run folder as data: names, selections, columns with units (written by experiment/, read by report/).
add_library(sylva_formats
  outputs.cpp
)
target_link_libraries(sylva_formats PUBLIC sylva::core PRIVATE fmt::fmt sylva_warnings)
add_library(sylva::formats ALIAS sylva_formats)
