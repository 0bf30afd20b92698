sylva_test(report_test base64_test.cpp csv_table_test.cpp ply_reader_test.cpp scene_view_test.cpp run_folder_test.cpp
           sweep_folder_test.cpp sweep_page_test.cpp report_test.cpp)
