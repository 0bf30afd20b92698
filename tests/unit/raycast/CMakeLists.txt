sylva_test(raycast_test ray_caster_test.cpp)
sylva_test(leaf_cloud_test leaf_cloud_test.cpp)
sylva_test(copies_test copies_test.cpp)
