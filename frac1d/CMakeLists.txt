# frac1d: a PKN fracture carrying proppant, integrated by CVODE, with the closure library
# as its viscosity law (issue 4; see README.md).
#   suspension_frac1d      the model and solver (physics only: no YAML, HDF5 or argv)
#   suspension_frac1d_io   scene reading, result files, plots, reports, the default run (the edge)
#   frac1d                 the command: frac1d run | convergence
#
# frac1d is a consumer of the suspension package and uses nothing else of the project: only
# the installed targets suspension::closure (the viscosity law) and suspension::common (the
# file conventions: errors, atomic writes, HDF5 with units, validated YAML, gnuplot PNGs;
# the descriptions of scene keys, suspension/engine/parameter_table.hpp).
# Two ways to build it, the same sources and targets:
#   - inside the project (add_subdirectory from the top-level CMakeLists.txt): those two
#     targets are the project's own;
#   - alone, against an installed suspension:
#       cmake -S frac1d -B build-frac1d -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-frac1d
#     find_package(suspension CONFIG REQUIRED COMPONENTS common) gives the same two targets
#     (tests/install/install_test.sh builds it that way in CI).
cmake_minimum_required(VERSION 3.25)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(frac1d VERSION 0.1.0 LANGUAGES C CXX
          DESCRIPTION "A PKN hydraulic fracture carrying proppant, with a suspension closure")
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  include(GNUInstallDirs)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  find_package(suspension 0.1 CONFIG REQUIRED COMPONENTS common)
  find_package(SUNDIALS REQUIRED)
  find_package(yaml-cpp REQUIRED)
  find_package(CLI11 CONFIG REQUIRED)
  option(SUSPENSION_INSTALL "Generate the install rules of frac1d" ON)
  # The project's warning flags (cmake/SuspensionWarnings.cmake is not part of the package).
  function(suspension_target_defaults target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                             -Wno-sign-conversion)
  endfunction()
  # The shipped tables of the installed package (its fitted closures): what `frac1d run`
  # searches after --tables and the share/suspension/tables next to its own executable.
  set(FRAC1D_TABLES_DIR ${suspension_TABLES_DIR})
else()
  set(FRAC1D_TABLES_DIR ${PROJECT_SOURCE_DIR}/tables)
endif()

add_library(suspension_frac1d STATIC
  src/params.cpp
  src/nordgren.cpp
  src/pkn_model.cpp
  src/pkn_layout.cpp
  src/bordered_band.cpp
  src/sundials.cpp
  src/integrator.cpp
  src/solver.cpp)
add_library(suspension::frac1d ALIAS suspension_frac1d)
target_include_directories(suspension_frac1d PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(suspension_frac1d
  PUBLIC suspension::closure
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared)
suspension_target_defaults(suspension_frac1d)

add_library(suspension_frac1d_io STATIC
  src/scene.cpp
  src/scene_parameters.cpp
  src/output.cpp
  src/convergence.cpp
  src/default_run.cpp)
add_library(suspension::frac1d_io ALIAS suspension_frac1d_io)
target_link_libraries(suspension_frac1d_io PUBLIC suspension::frac1d suspension::common
                                           PRIVATE yaml-cpp)
suspension_target_defaults(suspension_frac1d_io)

add_executable(frac1d src/main.cpp)
target_link_libraries(frac1d PRIVATE suspension::frac1d_io CLI11::CLI11)
if(FRAC1D_TABLES_DIR)
  target_compile_definitions(frac1d PRIVATE FRAC1D_SOURCE_TABLES="${FRAC1D_TABLES_DIR}")
endif()
suspension_target_defaults(frac1d)
if(SUSPENSION_INSTALL)
  install(TARGETS frac1d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/suspension/frac1d/scenes
          FILES_MATCHING PATTERN "*.yaml")
endif()
