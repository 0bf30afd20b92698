sylva_test(radiative_test replicates_test.cpp)
