add_executable(lut_bench lut_bench.cpp)
target_link_libraries(lut_bench PRIVATE sylva::sylva sylva_warnings)
target_compile_definitions(lut_bench PRIVATE SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
