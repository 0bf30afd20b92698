sylva_test(plants_test to_crowns_test.cpp)
