# suspension_run (suspension::run; namespace suspension::channel): the run driver shared by
# the channel methods (PD, SPH): `suspension run` (scene, progress, checkpoints, resume,
# adaptive stop, result file, H5MD snapshots, PNGs) and `suspension report error-vs-time`.
# It sees a method only through channel::Simulation and the method registry, which live
# below it, in the engine (include/suspension/engine/simulation.hpp).
# The engine libraries are not installed (cmake/README.md): suspension_common, HDF5 and OpenMP
# are build-tree link dependencies.
suspension_engine_library(run PIC
  SOURCES run_options.cpp series.cpp profile_accumulator.cpp disc_density.cpp estimator.cpp result_file.cpp h5md_writer.cpp pictures.cpp progress.cpp stop_signals.cpp driver.cpp report.cpp
  PUBLIC suspension::engine
         suspension::analysis
  PRIVATE $<BUILD_INTERFACE:suspension::common>
          $<BUILD_INTERFACE:hdf5::hdf5>
          $<BUILD_INTERFACE:OpenMP::OpenMP_CXX>)

# `suspension run` and `suspension report error-vs-time`. The methods register explicitly
# (campaign::register_methods); the command needs their libraries.
set_property(GLOBAL APPEND PROPERTY SUSPENSION_APP_SOURCES
  ${PROJECT_SOURCE_DIR}/libsuspension/src/app/run_command.cpp)
set_property(GLOBAL APPEND PROPERTY SUSPENSION_APP_LIBRARIES suspension_run)
foreach(method pd sph)
  if(TARGET suspension_${method} AND EXISTS ${SUSPENSION_INCLUDE_DIR}/suspension/methods/${method}/register.hpp)
    set_property(GLOBAL APPEND PROPERTY SUSPENSION_APP_LIBRARIES suspension_${method})
  endif()
endforeach()

