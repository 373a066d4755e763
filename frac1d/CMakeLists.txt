# frac1d: a PKN fracture carrying proppant, integrated by CVODE, with the closure library
# as its viscosity law (issue 4; see README.md).
#   suspension_frac1d      the model and solver (physics only: no YAML, HDF5 or argv)
#   suspension_frac1d_io   scene reading, result files, plots, reports (the edge)
#   frac1d                 the command: frac1d run | convergence
add_library(suspension_frac1d STATIC
  src/params.cpp
  src/nordgren.cpp
  src/front_history.cpp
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
