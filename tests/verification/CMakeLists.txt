sylva_test(verification_test gap_fraction_test.cpp view_factor_test.cpp radiosity_test.cpp brf_test.cpp photon_test.cpp crowns_test.cpp porous_hotspot_test.cpp elements_test.cpp
  closed_internodes_test.cpp copies_test.cpp)
