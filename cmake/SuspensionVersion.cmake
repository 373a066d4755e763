# Commit and build date, written into every output file as provenance. The header is written at
# configure time and brought up to date before every build by the target suspension_version
# (SuspensionVersionWrite.cmake): the commit in an output is the commit of the sources built,
# not that of the last configure. The top-level CMakeLists makes suspension_common (which carries
# the header's include directory to everything that includes it) depend on it.
set(SUSPENSION_VERSION_HEADER ${PROJECT_BINARY_DIR}/generated/suspension/version.hpp)
set(_suspension_version_args
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DHEADER=${SUSPENSION_VERSION_HEADER}
    -DTEMPLATE=${PROJECT_SOURCE_DIR}/cmake/version.hpp.in -DPROJECT_VERSION=${PROJECT_VERSION}
    -P ${PROJECT_SOURCE_DIR}/cmake/SuspensionVersionWrite.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${_suspension_version_args})
add_custom_target(suspension_version
                  COMMAND ${CMAKE_COMMAND} ${_suspension_version_args}
                  BYPRODUCTS ${SUSPENSION_VERSION_HEADER}
                  COMMENT "provenance: the commit of the sources (git describe)"
                  VERBATIM)
