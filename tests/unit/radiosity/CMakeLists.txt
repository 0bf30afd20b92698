sylva_test(radiosity_test dense_test.cpp)
