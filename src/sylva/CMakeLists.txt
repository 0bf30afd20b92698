# One library per concept, listed from the bottom layer up (docs/architecture.md); sylva::sylva links them all.
add_subdirectory(core)
add_subdirectory(input)
add_subdirectory(formats)
add_subdirectory(scene)
add_subdirectory(raycast)
add_subdirectory(crowns)
add_subdirectory(radiative)
add_subdirectory(radiosity)
add_subdirectory(photon)
add_subdirectory(sensors)
add_subdirectory(lsystem)
add_subdirectory(plants)
add_subdirectory(models)
add_subdirectory(experiment)
add_subdirectory(report)  # reads run folders' files: links core only, after experiment that writes them

add_library(sylva INTERFACE)
target_link_libraries(sylva INTERFACE
  sylva::core sylva::input sylva::formats sylva::scene sylva::raycast sylva::crowns sylva::radiative sylva::radiosity sylva::photon
  sylva::sensors sylva::lsystem sylva::plants sylva::models sylva::experiment sylva::report)
add_library(sylva::sylva ALIAS sylva)
