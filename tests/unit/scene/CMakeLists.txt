sylva_test(scene_test scene_test.cpp optics_test.cpp mesh_io_test.cpp lad_test.cpp elements_test.cpp)
