# The Fortran 2008 module suspension_closure over the C API (ISO_C_BINDING): the shared
# library libsuspension_fortran.so, the compiled module file suspension_closure.mod
# (installed to include/suspension/fortran: .mod files belong to one gfortran version) and
# suspension-fortran.pc, so that
#   gfortran prog.f90 $(pkg-config --cflags --libs suspension-fortran)
# builds a program against an installed (and moved) prefix.
add_library(suspension_fortran SHARED suspension_closure.f90)
add_library(suspension::fortran ALIAS suspension_fortran)
set(fortran_module_dir ${PROJECT_BINARY_DIR}/fortran-modules)
set_target_properties(suspension_fortran PROPERTIES
  OUTPUT_NAME suspension_fortran
  EXPORT_NAME fortran
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  Fortran_MODULE_DIRECTORY ${fortran_module_dir}
  Fortran_STANDARD 2008)
target_compile_options(suspension_fortran PRIVATE -std=f2008 -Wall -Wextra -Werror)
target_include_directories(suspension_fortran PUBLIC
  $<BUILD_INTERFACE:${fortran_module_dir}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/suspension/fortran>)
target_link_libraries(suspension_fortran PUBLIC suspension::closure)

if(SUSPENSION_INSTALL)
  install(TARGETS suspension_fortran EXPORT suspensionTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${fortran_module_dir}/suspension_closure.mod
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/suspension/fortran)
  file(RELATIVE_PATH SUSPENSION_PC_UP "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
  configure_file(${PROJECT_SOURCE_DIR}/cmake/suspension-fortran.pc.in
                 ${PROJECT_BINARY_DIR}/suspension-fortran.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/suspension-fortran.pc
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
