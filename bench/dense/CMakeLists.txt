add_executable(dense_bench dense_bench.cpp)
target_link_libraries(dense_bench PRIVATE sylva::sylva sylva_warnings)
