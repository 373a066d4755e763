# frac1d: a PKN fracture carrying proppant, integrated by CVODE, with the closure library
# as its viscosity law (issue 4; see README.md).
#   suspension_frac1d      the model and solver (physics only: no YAML, HDF5 or argv)
#   suspension_frac1d_io   scene reading, result files, plots, reports (the edge)
#   frac1d                 the command: frac1d run | convergence
add_library(suspension_frac1d STATIC
  src/params.cpp
  src/nordgren.cpp
  src/pkn_model.cpp
  src/bordered_band.cpp
  src/sundials.cpp
  src/solver.cpp)
add_library(suspension::frac1d ALIAS suspension_frac1d)
target_include_directories(suspension_frac1d PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(suspension_frac1d
  PUBLIC suspension::closure suspension::common
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared)
suspension_target_defaults(suspension_frac1d)

add_library(suspension_frac1d_io STATIC
  src/scene.cpp
  src/output.cpp
  src/convergence.cpp)
add_library(suspension::frac1d_io ALIAS suspension_frac1d_io)
target_link_libraries(suspension_frac1d_io PUBLIC suspension::frac1d suspension::common)
suspension_target_defaults(suspension_frac1d_io)

add_executable(frac1d src/main.cpp)
target_link_libraries(frac1d PRIVATE suspension::frac1d_io CLI11::CLI11 yaml-cpp)
target_compile_definitions(frac1d PRIVATE FRAC1D_SOURCE_TABLES="${PROJECT_SOURCE_DIR}/tables")
suspension_target_defaults(frac1d)
if(SUSPENSION_INSTALL)
  install(TARGETS frac1d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/suspension/frac1d/scenes
          FILES_MATCHING PATTERN "*.yaml")
endif()
