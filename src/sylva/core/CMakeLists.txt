set(band_set_files ${PROJECT_SOURCE_DIR}/data/bands/sentinel2a-msi.csv ${PROJECT_SOURCE_DIR}/data/bands/landsat8-oli.csv)
set(band_set_header ${PROJECT_BINARY_DIR}/generated/sylva/builtin_band_sets.hpp)
string(REPLACE ";" "|" band_set_list "${band_set_files}")
add_custom_command(OUTPUT ${band_set_header}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${band_set_header} -DFILES=${band_set_list} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_band_sets.cmake
  DEPENDS ${band_set_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_band_sets.cmake
  COMMENT "Embedding the named band sets" VERBATIM)

add_library(sylva_core
  atomic_file.cpp
  band_response.cpp
  band_sets.cpp
  cancel.cpp
  distributed.cpp
  error.cpp
  options.cpp
  progress.cpp
  resources.cpp
  parallel.cpp
  spectral.cpp
  ${band_set_header}
)
target_include_directories(sylva_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_dependencies(sylva_core sylva_version_info)
target_link_libraries(sylva_core PUBLIC fmt::fmt TBB::tbb Threads::Threads PRIVATE sylva_warnings)
if(SYLVA_WITH_MPI)
  target_link_libraries(sylva_core PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sylva_core PRIVATE SYLVA_WITH_MPI=1)
endif()
add_library(sylva::core ALIAS sylva_core)
