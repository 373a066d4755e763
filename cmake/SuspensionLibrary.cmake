# suspension_engine_library(<name> SOURCES ... [PUBLIC ...] [PRIVATE ...] [PIC])
#
# One internal static library of the engine layers (particles, interactions, rigid, engine,
# analysis, run, campaign): target suspension_<name>, alias suspension::<name>, the
# project's include root (build tree and install tree), the given PUBLIC/PRIVATE links and
# the project's warning flags (suspension_target_defaults). PIC: position-independent code
# (the libraries linked into the Python module or a shared library); the hot-loop libraries
# are left without it. These libraries are not installed (cmake/README.md).
function(suspension_engine_library name)
  cmake_parse_arguments(ARG "PIC" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "suspension_engine_library(${name}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  set(target suspension_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(suspension::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  if(ARG_PIC)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${SUSPENSION_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  suspension_target_defaults(${target})
endfunction()
