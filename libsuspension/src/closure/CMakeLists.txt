# suspension_closure (suspension::closure): the viscosity closures mu_r(c) with their
# derivatives, the closure file, the C API and the fits. A shared library that keeps its
# dependencies (suspension::common, yaml-cpp, HDF5, Eigen) private, so an installed
# consumer needs nothing but the library and its headers.
add_library(suspension_closure SHARED
  laws.cpp
  closure.cpp
  tabulated.cpp
  closure_file.cpp
  c_api.cpp
  fit.cpp
  table_io.cpp
  format.cpp)
add_library(suspension::closure ALIAS suspension_closure)
set_target_properties(suspension_closure PROPERTIES
  OUTPUT_NAME suspension_closure
  EXPORT_NAME closure
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  # Export only what is marked SUSPENSION_CLOSURE_API (closure_export.h) ...
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(suspension_closure PRIVATE SUSPENSION_CLOSURE_BUILDING)
# ... and none of the static project utilities linked into it.
target_link_options(suspension_closure PRIVATE "LINKER:--exclude-libs,ALL")
target_include_directories(suspension_closure PUBLIC
  $<BUILD_INTERFACE:${SUSPENSION_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(suspension_closure PRIVATE
  $<BUILD_INTERFACE:suspension::common> yaml-cpp Eigen3::Eigen)
suspension_target_defaults(suspension_closure)

# The `suspension closure ...` and `suspension demo` commands.
set_property(GLOBAL APPEND PROPERTY SUSPENSION_APP_SOURCES
  ${PROJECT_SOURCE_DIR}/libsuspension/src/app/closure_command.cpp
  ${PROJECT_SOURCE_DIR}/libsuspension/src/app/closure_fit_command.cpp
  ${PROJECT_SOURCE_DIR}/libsuspension/src/app/demo_command.cpp)
set_property(GLOBAL APPEND PROPERTY SUSPENSION_APP_LIBRARIES suspension_closure)

if(SUSPENSION_INSTALL)
  install(TARGETS suspension_closure EXPORT suspensionTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES
    ${SUSPENSION_INCLUDE_DIR}/suspension/closure.h
    ${SUSPENSION_INCLUDE_DIR}/suspension/closure_export.h
    ${SUSPENSION_INCLUDE_DIR}/suspension/closure.hpp
    ${SUSPENSION_INCLUDE_DIR}/suspension/fit.hpp
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/suspension)
  # closure.hpp throws the project's one exception family: its header is public too (and
  # its forwarding header at the path before issue 13, src/core/CMakeLists.txt).
  suspension_install_common_headers(core error)
endif()

# Language bindings of the closure API (README "Python", "Fortran"). Each is on by default
# when its toolchain is found, and can be switched off.
# Python: Debian's interpreter (/usr/bin/python3, which has numpy and pytest) is preferred
# over whatever `python3` is first on PATH; override with -DPython_EXECUTABLE=...
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the bindings and their tests")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
option(SUSPENSION_PYTHON "Build the Python module suspension (pybind11)" ${pybind11_FOUND})
if(SUSPENSION_PYTHON)
  if(NOT pybind11_FOUND)
    find_package(pybind11 CONFIG REQUIRED)
  endif()
  add_subdirectory(python)
endif()

include(CheckLanguage)
check_language(Fortran)
set(suspension_fortran_default OFF)
if(CMAKE_Fortran_COMPILER)
  set(suspension_fortran_default ON)
endif()
option(SUSPENSION_FORTRAN "Build the Fortran 2008 module suspension_closure (gfortran)"
       ${suspension_fortran_default})
if(SUSPENSION_FORTRAN)
  enable_language(Fortran)
  add_subdirectory(fortran)
endif()
