# `cmake --install`: the libraries, their headers and the command-line tool, with exported targets so that
# another CMake project finds them: find_package(sylva) gives sylva::sylva (everything) and its parts,
# sylva::core, sylva::scene, sylva::radiosity, sylva::experiment, ... (docs/architecture.md lists them).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(sylva_parts core input formats scene raycast crowns radiative radiosity photon sensors lsystem plants models
    experiment report)
set(sylva_install_targets sylva sylva_warnings)
foreach(part IN LISTS sylva_parts)
  set_target_properties(sylva_${part} PROPERTIES EXPORT_NAME ${part})
  list(APPEND sylva_install_targets sylva_${part})
endforeach()
set_target_properties(sylva_warnings PROPERTIES EXPORT_NAME warnings)

install(TARGETS ${sylva_install_targets} EXPORT sylvaTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS sylva_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/sylva/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sylva
        FILES_MATCHING PATTERN "*.hpp")

set(sylva_config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/sylva)
install(EXPORT sylvaTargets NAMESPACE sylva:: DESTINATION ${sylva_config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sylvaConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/sylvaConfig.cmake INSTALL_DESTINATION ${sylva_config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sylvaConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sylvaConfig.cmake ${PROJECT_BINARY_DIR}/sylvaConfigVersion.cmake
        DESTINATION ${sylva_config_dir})
