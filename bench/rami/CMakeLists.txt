add_executable(rami_bench rami_bench.cpp)
target_link_libraries(rami_bench PRIVATE sylva::sylva sylva_warnings)
