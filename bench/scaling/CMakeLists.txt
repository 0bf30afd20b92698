add_executable(scaling_bench scaling_bench.cpp)
target_link_libraries(scaling_bench PRIVATE sylva::sylva sylva_warnings)
