sylva_test(radiosity_test dense_test.cpp replicated_test.cpp)
