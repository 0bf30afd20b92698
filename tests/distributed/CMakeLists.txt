# sylva under mpirun, end to end (mpi_test.py; docs/distributed.md): the same files on 1, 2 and 3 ranks as
# without a launcher, more ranks than work, a rank killed, mpirun interrupted, an input error. Registered only
# in a build with SYLVA_WITH_MPI and an mpirun; each case starts its own mpirun over loopback and ends it.
if(NOT SYLVA_WITH_MPI)
  return()
endif()
find_program(SYLVA_MPIRUN NAMES mpirun)  # OpenMPI's (Debian: openmpi-bin); mpi_test.py skips another
if(NOT SYLVA_MPIRUN)
  message(STATUS "sylva: no mpirun found: tests/distributed not registered (Debian: openmpi-bin)")
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(out ${CMAKE_CURRENT_BINARY_DIR})
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(mpi_test ${Python3_EXECUTABLE} ${here}/mpi_test.py --sylva $<TARGET_FILE:sylva_cli> --mpirun ${SYLVA_MPIRUN})

function(sylva_mpi_test name ranks timeout regex)
  add_test(NAME distributed.${name} COMMAND ${mpi_test} --out ${out}/${name} ${ARGN})
  # Up to 3 ranks on the 2 cores of CI: PROCESSORS keeps ctest -j 2 from starting other tests beside them.
  set_tests_properties(distributed.${name} PROPERTIES PROCESSORS ${ranks} TIMEOUT ${timeout}
    SKIP_RETURN_CODE 77 PASS_REGULAR_EXPRESSION "${regex}")
endfunction()

# The same bytes for any rank count: radiosity, both solvers, a sweep, and a scene with less work than ranks.
set(same_files brf.csv energy.csv patches.csv fractions.csv)
sylva_mpi_test(same_radiosity 3 240 "identical: " same ${here}/radiosity.yaml --files ${same_files})
sylva_mpi_test(same_both 3 240 "identical: " same ${here}/both.yaml --files ${same_files} brf_photon.csv energy_photon.csv)
sylva_mpi_test(same_sweep 3 240 "identical: " same ${here}/sweep.yaml --files brf.csv energy.csv)
# A sweep killed whole (a node lost) and resumed on another rank count: the uninterrupted sweep's files.
sylva_mpi_test(resume_sweep 3 300 "resumed identical: " resume ${here}/resume_sweep.yaml --files brf.csv energy.csv)
sylva_mpi_test(more_ranks_than_work 3 120 "identical: " same ${here}/tiny.yaml --ranks 3 --files ${same_files})

# Failures end the whole job: a rank killed, mpirun interrupted, an input error (no hang, no file, no process).
sylva_mpi_test(rank_killed 2 120 "stopped cleanly" kill ${here}/long.yaml)
sylva_mpi_test(mpirun_sigint 2 120 "stopped cleanly" sigint ${here}/long.yaml)
sylva_mpi_test(bad_input 2 90 "one message, exit code 1" bad-input ${here}/bad_key.yaml)
