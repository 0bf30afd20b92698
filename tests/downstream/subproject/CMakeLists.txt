# A project that adds sylva's source tree as a subdirectory: it gets the libraries and the tool, without
# sylva's tests, benchmarks, Python module or install rules (tests/downstream/run.sh configures it).
cmake_minimum_required(VERSION 3.25)
project(sylva_subproject LANGUAGES CXX)
add_subdirectory(${SYLVA_SOURCE_DIR} sylva)
foreach(option SYLVA_BUILD_TESTS SYLVA_BUILD_BENCH SYLVA_BUILD_PYTHON SYLVA_INSTALL)
  if(${option})
    message(FATAL_ERROR "${option} is on in a project that adds sylva as a subdirectory")
  endif()
endforeach()
if(NOT TARGET sylva::sylva OR TARGET core_test)
  message(FATAL_ERROR "sylva as a subdirectory: expected sylva::sylva and no test targets")
endif()
message(STATUS "sylva as a subdirectory: libraries only")
