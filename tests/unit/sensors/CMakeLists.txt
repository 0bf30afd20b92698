sylva_test(sensors_test radiance_test.cpp brf_sensor_test.cpp)
