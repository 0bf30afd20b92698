sylva_test(crowns_test ellipsoid_test.cpp crown_test.cpp paper_scheme_test.cpp crowns_file_test.cpp)
