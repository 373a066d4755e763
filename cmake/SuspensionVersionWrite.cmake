# Writes the provenance header (cmake -P; arguments SOURCE_DIR, HEADER, TEMPLATE, PROJECT_VERSION):
# the commit `git describe --always --dirty` names now, and the time the header was written.
# Run at configure time and before every build (target suspension_version, SuspensionVersion.cmake),
# so an incremental build never stamps its outputs with the commit of an older configure. The
# header is rewritten only when the commit changed: an unchanged tree recompiles nothing.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE SUSPENSION_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE _git_rc)
if(NOT _git_rc EQUAL 0 OR SUSPENSION_GIT_COMMIT STREQUAL "")
  set(SUSPENSION_GIT_COMMIT "unknown")
endif()
if(EXISTS ${HEADER})
  file(READ ${HEADER} _old)
  string(FIND "${_old}" "git_commit = \"${SUSPENSION_GIT_COMMIT}\";" _at)
  if(NOT _at EQUAL -1)
    return()
  endif()
endif()
string(TIMESTAMP SUSPENSION_BUILD_DATE "%Y-%m-%dT%H:%M:%SZ" UTC)
configure_file(${TEMPLATE} ${HEADER} @ONLY)
