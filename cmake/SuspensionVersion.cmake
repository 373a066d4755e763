# Commit and build date, written into every output file as provenance.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE SUSPENSION_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE _git_rc)
if(NOT _git_rc EQUAL 0 OR SUSPENSION_GIT_COMMIT STREQUAL "")
  set(SUSPENSION_GIT_COMMIT "unknown")
endif()
string(TIMESTAMP SUSPENSION_BUILD_DATE "%Y-%m-%dT%H:%M:%SZ" UTC)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${PROJECT_BINARY_DIR}/generated/suspension/version.hpp @ONLY)
