sylva_test(input_test yaml_input_test.cpp)
