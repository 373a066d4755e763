# libsuspension: the library (closures, particle simulations, analysis) and the
# `suspension` command. One folder per physics family under src/, each with its own
# CMakeLists.txt and README.md; public headers under include/suspension/.
set(SUSPENSION_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)

# suspension::common (static; installed as the package's component `common`) is two layers:
add_subdirectory(src/core)      # core: the exception family, ranges, scratch folders
add_subdirectory(src/io)        # io: atomic files, HDF5, YAML, gnuplot
# suspension::closure (shared; C and C++ API, fitting) and the other components:
foreach(component closure analysis particles interactions rigid engine methods/pd methods/sph run campaign)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${component}/CMakeLists.txt)
    add_subdirectory(src/${component})
  endif()
endforeach()
add_subdirectory(src/app)       # the `suspension` command
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
