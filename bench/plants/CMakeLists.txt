add_executable(plants_bench plants_bench.cpp)
target_link_libraries(plants_bench PRIVATE sylva::sylva sylva_warnings)
target_compile_definitions(plants_bench PRIVATE SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
