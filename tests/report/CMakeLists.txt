# The report end to end (docs/report.md): tiny runs written with --report or `sylva report`, each report
# opened in headless Chromium by browser_test.py (console errors, requests, charts, the 3D canvas drawn),
# with a screenshot of each kept in screenshots/ of this build folder; and the messages of bad folders.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(browser ${Python3_EXECUTABLE} ${here}/browser_test.py)

# A plane run with both solvers, written by `sylva run --report`.
add_test(NAME report.run_plane
         COMMAND sylva_cli -q run ${PROJECT_SOURCE_DIR}/tests/cli/small_run.yaml -o ${out}/plane --force --report)
set_tests_properties(report.run_plane PROPERTIES FIXTURES_SETUP report_plane
  PASS_REGULAR_EXPRESSION "wrote 16 files in .*plane\nwrote .*plane/report.html \\([0-9.]+ MB, 3D view of all 328 patches\\)")
add_test(NAME report.browser_plane COMMAND ${browser} ${out}/plane/report.html --screenshot ${out}/screenshots/plane.png
         --expect-sections experiment,scene,brf,energy,solvers --expect-scene)

# A hemisphere run with both solvers and a picture, then `sylva report` with a patch budget below its size.
add_test(NAME report.run_hemisphere COMMAND sylva_cli -q run ${here}/hemisphere.yaml -o ${out}/hemisphere --force)
add_test(NAME report.write_hemisphere COMMAND sylva_cli report ${out}/hemisphere --max-patches 30)
set_tests_properties(report.run_hemisphere PROPERTIES FIXTURES_SETUP report_hemisphere_run)
set_tests_properties(report.write_hemisphere PROPERTIES FIXTURES_REQUIRED report_hemisphere_run FIXTURES_SETUP report_hemisphere
  PASS_REGULAR_EXPRESSION "wrote .*hemisphere/report.html \\([0-9.]+ MB, 3D view of 30 of 56 patches\\)")
add_test(NAME report.browser_hemisphere COMMAND ${browser} ${out}/hemisphere/report.html
         --screenshot ${out}/screenshots/hemisphere.png --expect-sections experiment,pictures,scene,brf,energy,solvers --expect-scene)

# The output of sylva compare (nd.csv, no run.json): the plane run against a sparser canopy.
add_test(NAME report.run_sparse COMMAND sylva_cli -q run ${here}/sparse.yaml -o ${out}/sparse --force)
add_test(NAME report.compare COMMAND sylva_cli compare ${out}/plane ${out}/sparse -o ${out}/compare --force)
add_test(NAME report.write_compare COMMAND sylva_cli report ${out}/compare)
set_tests_properties(report.run_sparse PROPERTIES FIXTURES_SETUP report_sparse)
set_tests_properties(report.compare PROPERTIES FIXTURES_REQUIRED "report_plane;report_sparse" FIXTURES_SETUP report_compare_run)
set_tests_properties(report.write_compare PROPERTIES FIXTURES_REQUIRED report_compare_run FIXTURES_SETUP report_compare
  PASS_REGULAR_EXPRESSION "wrote .*compare/report.html")
add_test(NAME report.browser_compare COMMAND ${browser} ${out}/compare/report.html --screenshot ${out}/screenshots/compare.png
         --expect-sections comparison,nd)

# A sweep by `sylva run` (a numeric axis, the LAI, and a categorical one, the soil's reflectance per band),
# then `sylva report`, which notes nothing missing; and a sweep's folder written by hand whose two keys vary
# together (sweep_zipped/README.txt). The browser counts each chart's curves (bands; twice for the energy:
# canopy and albedo) and points, and switches a <select> of each kind.
add_test(NAME report.run_sweep COMMAND sylva_cli -q run ${here}/sweep.yaml -o ${out}/sweep_run --force)
add_test(NAME report.write_sweep COMMAND sylva_cli report ${out}/sweep_run)
set_tests_properties(report.run_sweep PROPERTIES FIXTURES_SETUP report_sweep_run)
set_tests_properties(report.write_sweep PROPERTIES FIXTURES_REQUIRED report_sweep_run FIXTURES_SETUP report_sweep
  PASS_REGULAR_EXPRESSION "^wrote .*sweep_run/report.html \\([0-9.]+ MB\\) in")
add_test(NAME report.browser_sweep COMMAND ${browser} ${out}/sweep_run/report.html --screenshot ${out}/screenshots/sweep.png
         --expect-sections experiment,brf,energy --forbid-sections pictures,scene,solvers
         --expect-chart sweep-brf-0=2,6 --expect-chart sweep-brf-1=2,4 --expect-chart sweep-energy-0=4,12
         --expect-chart sweep-energy-1=4,8 --switch sweep-brf-0-view --switch sweep-brf-0-axis-1
         --switch sweep-brf-1-axis-0 --switch sweep-energy-1-axis-0)
file(COPY ${here}/sweep_zipped DESTINATION ${out})
add_test(NAME report.write_sweep_zipped COMMAND sylva_cli report ${out}/sweep_zipped)
set_tests_properties(report.write_sweep_zipped PROPERTIES FIXTURES_SETUP report_sweep_zipped
  PASS_REGULAR_EXPRESSION "^wrote .*sweep_zipped/report.html \\([0-9.]+ MB\\) in")
add_test(NAME report.browser_sweep_zipped COMMAND ${browser} ${out}/sweep_zipped/report.html
         --screenshot ${out}/screenshots/sweep_zipped.png --expect-sections experiment,brf,energy --forbid-sections pictures,scene
         --expect-chart sweep-brf-0=3,9 --expect-chart sweep-brf-1=3,6 --expect-chart sweep-energy-0=6,18
         --expect-chart sweep-energy-1=6,12 --switch sweep-brf-0-view --switch sweep-brf-1-axis-0 --switch sweep-energy-0-axis-1)

set_tests_properties(report.browser_plane PROPERTIES FIXTURES_REQUIRED report_plane)
set_tests_properties(report.browser_sweep PROPERTIES FIXTURES_REQUIRED report_sweep)
set_tests_properties(report.browser_sweep_zipped PROPERTIES FIXTURES_REQUIRED report_sweep_zipped)
set_tests_properties(report.browser_hemisphere PROPERTIES FIXTURES_REQUIRED report_hemisphere)
set_tests_properties(report.browser_compare PROPERTIES FIXTURES_REQUIRED report_compare)
set_tests_properties(report.browser_plane report.browser_hemisphere report.browser_compare report.browser_sweep
  report.browser_sweep_zipped PROPERTIES
  PASS_REGULAR_EXPRESSION "1 passed, 0 failed" TIMEOUT 60)

# Folders that are not run folders, and bad files in one: the message names the folder or file, exit code 1.
file(COPY ${here}/bad DESTINATION ${out})
function(sylva_bad_report name folder regex)
  add_test(NAME report.bad.${name} COMMAND sylva_cli report ${folder})
  set_tests_properties(report.bad.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
  add_test(NAME report.bad.${name}_exit_code COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:sylva_cli>
    -DARGS=report\;${folder} -DEXPECT=1 -P ${PROJECT_SOURCE_DIR}/tests/cli/exit_code.cmake)
endfunction()
sylva_bad_report(missing_folder ${out}/bad/none "sylva: error: '.*/bad/none' does not exist")
sylva_bad_report(not_a_run ${out}/bad/not_a_run
  "sylva: error: '.*/bad/not_a_run' is not a sylva run folder: it has no run.json \\(nor the nd.csv of sylva compare\\)")
sylva_bad_report(malformed_csv ${out}/bad/malformed_csv "sylva: error: .*/malformed_csv/brf.csv:3: column 'brf' = 'x' is not a number")
sylva_bad_report(truncated_ply ${out}/bad/truncated_ply
  "sylva: error: .*/truncated_ply/scene.ply: truncated: the header announces 3 vertices and 1 faces, at least 59 bytes, but 56 bytes follow it")
sylva_bad_report(sweep_axes ${out}/bad/sweep_axes
  "sylva: error: .*/sweep_axes/brf.csv:1: column 2 is 'sun.zenith' where 'band' follows run.json's 1 swept keys \\(is it a swept key that run.json does not list\\?\\)")
# `sylva run --report` on a sweep writes the sweep's page after its tables.
add_test(NAME report.run_sweep_with_report
         COMMAND sylva_cli -q run ${CMAKE_CURRENT_SOURCE_DIR}/sweep.yaml -o ${out}/sweep_with_report --force --report)
set_tests_properties(report.run_sweep_with_report PROPERTIES PASS_REGULAR_EXPRESSION "sweep: 6 runs.*wrote .*sweep_with_report/report.html")
