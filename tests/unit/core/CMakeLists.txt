sylva_test(core_test rng_test.cpp sampling_test.cpp vec_test.cpp spectral_test.cpp progress_test.cpp parallel_test.cpp
  cancel_test.cpp resources_test.cpp band_response_test.cpp band_sets_test.cpp distributed_test.cpp)
