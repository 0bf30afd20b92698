# Not a timing benchmark: the tables and figures of docs/paper-simplified.md from the runs' outputs.
add_executable(sylva_simplified_figures paper_simplified_figures.cpp)
target_link_libraries(sylva_simplified_figures PRIVATE sylva::sylva sylva_warnings)
