set(grammar_files ${PROJECT_SOURCE_DIR}/data/plants/aspen.lsys ${PROJECT_SOURCE_DIR}/data/plants/grass.lsys)
set(grammar_header ${PROJECT_BINARY_DIR}/generated/sylva/plants/builtin_grammars.hpp)
string(REPLACE ";" "|" grammar_list "${grammar_files}")
add_custom_command(OUTPUT ${grammar_header}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${grammar_header} -DFILES=${grammar_list} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_grammars.cmake
  DEPENDS ${grammar_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_grammars.cmake
  COMMENT "Embedding the plant grammars" VERBATIM)

add_library(sylva_plants
  structure.cpp
  plant_model.cpp
  placement.cpp
  to_crowns.cpp
  ${grammar_header}
)
target_link_libraries(sylva_plants PUBLIC sylva::scene sylva::lsystem sylva::crowns PRIVATE sylva_warnings)
add_library(sylva::plants ALIAS sylva_plants)
