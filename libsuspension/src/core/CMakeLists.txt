# suspension_common (suspension::common): the file conventions every suspension product
# follows: one exception family (errors naming file, key, value and allowed range), atomic
# writes, HDF5 files with a units attribute on every dataset and provenance, validated YAML
# reading, gnuplot PNGs. Static. Installed and exported (its own export set,
# suspensionCommonTargets: find_package(suspension COMPONENTS common)) because a fracture
# code writing products beside suspension's uses it: frac1d does (frac1d/CMakeLists.txt).
# Its headers include yaml-cpp's, and it links HDF5: the package's config finds both only
# when the component is asked for, so a closure-only consumer needs neither.
#
# One library, two layers (libsuspension/README.md, "Folders"): core (this folder: the
# exception family, ranges, scratch folders; includes nothing of the project) and io
# (../io: atomic files, HDF5, YAML, PNGs, on core), which adds its sources and its
# dependencies to this target. The headers before that split, suspension/common/*.hpp,
# stay installed as forwarding headers (include/suspension/common/README.md).
add_library(suspension_common STATIC
  error.cpp
  range.cpp)
add_library(suspension::common ALIAS suspension_common)
set_target_properties(suspension_common PROPERTIES EXPORT_NAME common)
target_include_directories(suspension_common PUBLIC
  $<BUILD_INTERFACE:${SUSPENSION_INCLUDE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(suspension_common PUBLIC cxx_std_17)
suspension_target_defaults(suspension_common)
# suspension_install_common_headers(<folder> <name>...): installs suspension/<folder>/<name>.hpp
# and its forwarding header at the path before issue 13, suspension/common/<name>.hpp.
function(suspension_install_common_headers folder)
  foreach(name ${ARGN})
    install(FILES ${SUSPENSION_INCLUDE_DIR}/suspension/${folder}/${name}.hpp
      DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/suspension/${folder})
    install(FILES ${SUSPENSION_INCLUDE_DIR}/suspension/common/${name}.hpp
      DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/suspension/common)
  endforeach()
endfunction()
if(SUSPENSION_INSTALL)
  install(TARGETS suspension_common EXPORT suspensionCommonTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  # error.hpp is installed with the closure (closure.hpp throws its exceptions).
  suspension_install_common_headers(core range temp_dir)
  # The descriptions of scene keys (one per parameter: name, units, default, range, meaning;
  # issue 13) sit with the engine that uses them most, but include core only
  # (tests/common/source_rules.sh files the header in core): installed at the same path, so
  # that a consumer describes its scene keys the same way. frac1d does
  # (frac1d/src/scene_parameters.cpp).
  # Its reader (parameter_reader.hpp: core and io only, filed in io) goes with it: frac1d reads
  # its keys with the same function as PD and SPH.
  install(FILES ${SUSPENSION_INCLUDE_DIR}/suspension/engine/parameter_table.hpp
    ${SUSPENSION_INCLUDE_DIR}/suspension/engine/parameter_reader.hpp
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/suspension/engine)
endif()
