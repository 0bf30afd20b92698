# Benchmarks: see docs/performance.md for what they measure and the recorded results.
# They are built with the project but never run by CI (long benchmarks are not tests).
function(sylva_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sylva::sylva benchmark::benchmark sylva_warnings)
endfunction()

add_subdirectory(raycast)
add_subdirectory(lsystem)
add_subdirectory(photon)
add_subdirectory(radiosity)
add_subdirectory(crowns)
add_subdirectory(plants)
add_subdirectory(rami)
add_subdirectory(scaling)
add_subdirectory(dense)
add_subdirectory(lut)
