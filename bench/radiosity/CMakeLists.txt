add_executable(radiosity_bench radiosity_bench.cpp)
target_link_libraries(radiosity_bench PRIVATE sylva::sylva embree sylva_warnings)
target_compile_definitions(radiosity_bench PRIVATE SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(reuse_bias_bench reuse_bias_bench.cpp)
target_link_libraries(reuse_bias_bench PRIVATE sylva::sylva sylva_warnings)

add_executable(noise_bench noise_bench.cpp)
target_link_libraries(noise_bench PRIVATE sylva::sylva sylva_warnings)
