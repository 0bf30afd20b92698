add_library(sylva_core
  atomic_file.cpp
  cancel.cpp
  error.cpp
  progress.cpp
  resources.cpp
  parallel.cpp
  spectral.cpp
)
target_include_directories(sylva_core PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
add_dependencies(sylva_core sylva_version_info)
target_link_libraries(sylva_core PUBLIC fmt::fmt TBB::tbb Threads::Threads PRIVATE sylva_warnings)
add_library(sylva::core ALIAS sylva_core)
