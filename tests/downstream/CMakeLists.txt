# A project outside sylva's tree that uses an installed sylva through find_package (tests/downstream/run.sh
# installs it into a temporary prefix, then configures, builds and runs this).
cmake_minimum_required(VERSION 3.25)
project(sylva_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(sylva 0.1 REQUIRED)
add_executable(flat_soil flat_soil.cpp)
target_link_libraries(flat_soil PRIVATE sylva::radiosity sylva::sensors)
