# Stamp the git revision into the binary at build time (not only at configure
# time), so a run log can always be traced to the build that wrote it.
set(OPTIO_VERSION_CPP "${CMAKE_BINARY_DIR}/generated/version.cpp")
add_custom_target(optio_version_stamp
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DOUTPUT=${OPTIO_VERSION_CPP}
    -DVERSION=${PROJECT_VERSION}
    -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${OPTIO_VERSION_CPP}
  COMMENT "Stamping git revision")
