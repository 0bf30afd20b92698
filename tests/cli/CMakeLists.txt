# The command line, end to end: output and messages users see.
set(out ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME cli.version COMMAND sylva_cli --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^sylva [0-9]+\\.[0-9]+\\.[0-9]+ \\(git [0-9a-f]+(-dirty)?\\)")

add_test(NAME cli.scene_example
         COMMAND sylva_cli -q scene ${PROJECT_SOURCE_DIR}/examples/random_canopy.yaml -o ${out}/example --force)
set_tests_properties(cli.scene_example PROPERTIES PASS_REGULAR_EXPRESSION "leaf .* area index 1\\.2[0-9]+.*wrote scene.obj, scene.ply, structure.json, scene.png and scene_top.png")

add_test(NAME cli.scene_refuses_to_overwrite
         COMMAND sylva_cli -q scene ${PROJECT_SOURCE_DIR}/examples/random_canopy.yaml -o ${out}/example)
set_tests_properties(cli.scene_refuses_to_overwrite PROPERTIES
  DEPENDS cli.scene_example WILL_FAIL FALSE
  PASS_REGULAR_EXPRESSION "sylva: error: '.*scene.obj' exists; use --force to overwrite it")

add_test(NAME cli.scene_unknown_key COMMAND sylva_cli scene ${CMAKE_CURRENT_SOURCE_DIR}/bad_key.yaml -o ${out}/bad)
set_tests_properties(cli.scene_unknown_key PROPERTIES
  PASS_REGULAR_EXPRESSION "sylva: error: .*bad_key.yaml:6:3: unknown key 'scene.grund. in scene")

add_test(NAME cli.missing_file COMMAND sylva_cli scene /nonexistent.yaml)
set_tests_properties(cli.missing_file PROPERTIES PASS_REGULAR_EXPRESSION "sylva: error: cannot open '/nonexistent.yaml'")

# Exit codes: 1 for bad input, 2 for a bad command line.
add_test(NAME cli.exit_code_input COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:sylva_cli> -DARGS=scene\;${CMAKE_CURRENT_SOURCE_DIR}/bad_key.yaml -DEXPECT=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_code.cmake)
add_test(NAME cli.exit_code_usage COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:sylva_cli> -DARGS=scene\;--no-such-flag -DEXPECT=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/exit_code.cmake)

add_test(NAME cli.run_example
         COMMAND sylva_cli -q run ${PROJECT_SOURCE_DIR}/examples/random_canopy_brf.yaml -o ${out}/run --force)
set_tests_properties(cli.run_example PROPERTIES PASS_REGULAR_EXPRESSION "converged.*nir +albedo 0\\.5[0-9]+.*wrote 11 files")
add_test(NAME cli.run_writes_netcdf COMMAND ${CMAKE_COMMAND} -DRUN_DIR=${out}/run -P ${CMAKE_CURRENT_SOURCE_DIR}/netcdf_file.cmake)
set_tests_properties(cli.run_writes_netcdf PROPERTIES DEPENDS cli.run_example)

# Interruptions, resource guards, bad input and determinism (docs/reliability.md).
set(cli_dir ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME cli.interrupt_run_sigint
         COMMAND ${cli_dir}/interrupt.sh $<TARGET_FILE:sylva_cli> ${cli_dir}/long_run.yaml ${out}/interrupted_run INT 130 2)
add_test(NAME cli.interrupt_sweep_sigterm
         COMMAND ${cli_dir}/interrupt.sh $<TARGET_FILE:sylva_cli> ${cli_dir}/long_sweep.yaml ${out}/interrupted_sweep TERM 143 2)
set_tests_properties(cli.interrupt_run_sigint cli.interrupt_sweep_sigterm PROPERTIES
  PASS_REGULAR_EXPRESSION "interrupted cleanly" TIMEOUT 120)

add_test(NAME cli.memory_cap
         COMMAND sylva_cli -q --max-memory 5M run ${PROJECT_SOURCE_DIR}/examples/random_canopy_brf.yaml -o ${out}/capped --force)
set_tests_properties(cli.memory_cap PROPERTIES PASS_REGULAR_EXPRESSION
  "sylva: error: the run \\(estimate: .*\\) needs about [0-9.]+ MB of memory, more than the cap of 5\\.0 MB \\(--max-memory\\)")
add_test(NAME cli.memory_cap_exit_code COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:sylva_cli>
  -DARGS=--max-memory\;5M\;run\;${PROJECT_SOURCE_DIR}/examples/random_canopy_brf.yaml\;-o\;${out}/capped\;--force -DEXPECT=4
  -P ${cli_dir}/exit_code.cmake)
add_test(NAME cli.memory_cap_bad_size COMMAND sylva_cli --max-memory 4X scene ${cli_dir}/bad_key.yaml)
set_tests_properties(cli.memory_cap_bad_size PROPERTIES PASS_REGULAR_EXPRESSION "sylva: error: '4X' is not a size \\(examples: 4G, 512M, 100k\\)")

add_test(NAME cli.determinism COMMAND ${cli_dir}/determinism.sh $<TARGET_FILE:sylva_cli> ${cli_dir}/small_run.yaml ${out}/determinism)
set_tests_properties(cli.determinism PROPERTIES PASS_REGULAR_EXPRESSION "identical: ")

# One bad input file each: the message (file, line, column, key and value) and the exit code.
function(sylva_bad_input name file code command regex)
  add_test(NAME cli.bad.${name} COMMAND sylva_cli -q ${command} ${cli_dir}/bad/${file} -o ${out}/bad_${name} --force)
  set_tests_properties(cli.bad.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
  add_test(NAME cli.bad.${name}_exit_code COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:sylva_cli>
    -DARGS=-q\;${command}\;${cli_dir}/bad/${file}\;-o\;${out}/bad_${name}\;--force -DEXPECT=${code} -P ${cli_dir}/exit_code.cmake)
endfunction()
sylva_bad_input(rho_tau rho_tau.yaml 1 run
  "sylva: error: .*rho_tau.yaml:7:9: materials.leaf: component 'leaf', band nir \\(867 nm\\): front reflectance 0.6 \\+ transmittance 0.43 = 1.03 is above 1")
sylva_bad_input(negative_tile negative_tile.yaml 1 run "sylva: error: .*negative_tile.yaml:9:9: scene.tile: sizes \\[-1, 1\\] m must be positive")
sylva_bad_input(sun_below_horizon sun_below_horizon.yaml 1 run "sylva: error: .*sun_below_horizon.yaml:12:15: sun.zenith: 91 is outside \\[0, 89\\]")
sylva_bad_input(view_zenith_90 view_zenith_90.yaml 1 run "sylva: error: .*view_zenith_90.yaml:13:34: sensor.zenith.to: 90 is outside \\[-89.9, 89.9\\]")
sylva_bad_input(empty_scene empty_scene.yaml 1 run "sylva: error: .*empty_scene.yaml:9:3: the scene is empty")
sylva_bad_input(band_count band_count.yaml 1 run "sylva: error: .*band_count.yaml:6:23: materials.soil.reflectance: has 3 values for 2 bands \\(red, nir\\)")
sylva_bad_input(spectrum_value spectrum_value.yaml 1 run
  "sylva: error: .*spectrum_value.yaml:5:20: materials.leaf.spectrum: .*spectrum_value.csv:4: reflectance 1.3 at 700 nm is outside \\[0, 1\\]")
sylva_bad_input(leaf_without_transmittance leaf_without_transmittance.yaml 1 run
  "sylva: error: .*leaf_without_transmittance.yaml:5:20: materials.leaf.spectrum: the scene's leaves are 'leaf', and it gives no transmittance \\(its spectrum file has no transmittance column\\): give one .*or write `kind: opaque` for leaves that transmit nothing")
sylva_bad_input(view_key view_key.yaml 1 run
  "sylva: error: .*view_key.yaml:11:34: sensor.views\\[0\\].vza: is not a key of a view \\(known keys: zenith, azimuth")
sylva_bad_input(view_azimuth_360 view_azimuth_360.yaml 1 run
  "sylva: error: .*view_azimuth_360.yaml:11:50: sensor.views\\[0\\].azimuth: 360 is outside \\[0, 360\\)")
sylva_bad_input(view_twice view_twice.yaml 1 run
  "sylva: error: .*view_twice.yaml:11:64: sensor.views\\[1\\].zenith: sensor.views\\[1\\] is the same view as sensor.views\\[0\\] \\(zenith 10, azimuth 45\\): list each view once")
sylva_bad_input(wrong_type wrong_type.yaml 1 run "sylva: error: .*wrong_type.yaml:10:26: scene.random_leaves.count: expected a whole number, found 'many'")
sylva_bad_input(obj_index obj_index.yaml 1 scene "sylva: error: .*index_out_of_range.obj:4: face vertex index 4 is out of range \\(the file has 3 vertices so far\\)")
sylva_bad_input(obj_nan obj_nan.yaml 1 scene "sylva: error: .*nan.obj:2: vertex z inf is not finite")
sylva_bad_input(obj_truncated obj_truncated.yaml 1 scene "sylva: error: .*truncated.obj:3: vertex z '' is not a number")
sylva_bad_input(obj_degenerate obj_degenerate.yaml 0 scene "mesh degenerate.obj: 3 faces, 1 patches, 2 degenerate faces skipped")
sylva_bad_input(mesh_device mesh_device.yaml 1 scene "sylva: error: .*mesh_device.yaml:[0-9]+:[0-9]+: scene.mesh.file: cannot read '/dev/zero': not a regular file")
sylva_bad_input(grammar_error grammar_error.yaml 1 scene "sylva: error: .*bad_syntax.lsys:3:15: found '\\)', expected an expression")
# A folder given as the experiment is named as one (it used to read as an empty file: "found nothing").
sylva_bad_input(experiment_folder . 3 run "sylva: error: cannot read '.*bad/.': not a regular file")

# --outputs: the files written (brf, energy and their photon twins of solver: both, run.json), and a bad
# name refused before any work.
add_test(NAME cli.run_outputs
         COMMAND sylva_cli -q run ${cli_dir}/small_run.yaml -o ${out}/outputs --force --outputs brf.csv,energy.csv)
set_tests_properties(cli.run_outputs PROPERTIES PASS_REGULAR_EXPRESSION "wrote 5 files")
add_test(NAME cli.run_outputs_bad
         COMMAND sylva_cli -q run ${cli_dir}/small_run.yaml -o ${out}/outputs_bad --force --outputs brf.csv,ply)
set_tests_properties(cli.run_outputs_bad PROPERTIES PASS_REGULAR_EXPRESSION
  "sylva: error: --outputs: outputs\\[1\\] = 'ply' is not an output \\(names: brf.csv, .*, all\\)")
