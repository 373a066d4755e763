# suspension_common: project-internal utilities (errors, atomic files, HDF5, YAML,
# gnuplot). Static; it is in the export set only because the installed libraries link
# it privately. Its headers are not part of the installed API.
add_library(suspension_common STATIC
  error.cpp
  atomic_file.cpp
  hdf5.cpp
  yaml_reader.cpp
  plot.cpp)
add_library(suspension::common ALIAS suspension_common)
target_include_directories(suspension_common PUBLIC
  $<BUILD_INTERFACE:${SUSPENSION_INCLUDE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
target_link_libraries(suspension_common PUBLIC $<BUILD_INTERFACE:yaml-cpp> $<BUILD_INTERFACE:hdf5::hdf5>)
suspension_target_defaults(suspension_common)
if(SUSPENSION_INSTALL)
  install(TARGETS suspension_common EXPORT suspensionTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
