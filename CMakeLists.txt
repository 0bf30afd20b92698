cmake_minimum_required(VERSION 3.25)
project(sylva VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Tests, benchmarks and the Python module are built by default only when sylva is the top-level project: a
# project that adds it as a subdirectory gets the libraries and the command-line tool alone.
option(SYLVA_BUILD_TESTS "Build the unit and verification tests" ${PROJECT_IS_TOP_LEVEL})
option(SYLVA_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(SYLVA_INSTALL "Install rules for the libraries, headers, tool and CMake package" ${PROJECT_IS_TOP_LEVEL})
include(python/detect.cmake)
set(sylva_python_default OFF)
if(PROJECT_IS_TOP_LEVEL AND SYLVA_PYTHON_AVAILABLE)
  set(sylva_python_default ON)
endif()
option(SYLVA_BUILD_PYTHON "Build the Python module (python/)" ${sylva_python_default})
if(SYLVA_BUILD_PYTHON)
  # The module is a shared object that links the static libraries.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every dependency comes from Debian's packages (scripts/setup); nothing is downloaded.
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)  # brf.nc (experiment/netcdf_output.hpp)
# Runs over MPI ranks (core/distributed.hpp, docs/distributed.md): on when MPI is found. A build with it
# still runs as one process without a launcher.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: the C++ bindings are deprecated
find_package(MPI COMPONENTS CXX QUIET)
option(SYLVA_WITH_MPI "Run over MPI ranks under mpirun/srun" ${MPI_CXX_FOUND})
if(SYLVA_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "SYLVA_WITH_MPI is on but MPI was not found (Debian: libopenmpi-dev openmpi-bin)")
endif()

add_library(sylva_warnings INTERFACE)
target_compile_options(sylva_warnings INTERFACE "$<BUILD_INTERFACE:-Wall;-Wextra>")

include(cmake/version.cmake)

add_subdirectory(src/sylva)
add_subdirectory(apps/sylva)
if(SYLVA_INSTALL)
  include(cmake/install.cmake)
endif()

if(SYLVA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(SYLVA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(SYLVA_BUILD_PYTHON)
  add_subdirectory(python)
endif()
