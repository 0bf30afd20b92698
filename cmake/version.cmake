# Writes the version and the git revision into a generated header at build time, so `sylva --version`
# names the commit the binary was built from (with "-dirty" when the tree had uncommitted changes).
set(SYLVA_VERSION_HEADER "${PROJECT_BINARY_DIR}/generated/sylva/version_info.hpp")
add_custom_target(sylva_version_info
  COMMAND ${CMAKE_COMMAND}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${SYLVA_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${SYLVA_VERSION_HEADER}
  COMMENT "Recording the git revision")
