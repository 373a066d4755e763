# Install rules for the CMake package (find_package(suspension CONFIG)) and the
# pkg-config files. Only targets a user can use are exported (cmake/README.md):
#   export set suspensionTargets        suspension::closure, suspension::fortran
#   export set suspensionCommonTargets  suspension::common (component `common`)
# The simulation engine (particles, interactions, rigid, engine, pd, sph, run), analysis and campaign are
# static libraries of the `suspension` command, not installed: their interfaces are the
# command and its files. tests/install/install_test.sh checks the exported list.
include(CMakePackageConfigHelpers)
set(SUSPENSION_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/suspension)
set(SUSPENSION_TABLES_DIR ${CMAKE_INSTALL_DATADIR}/suspension/tables)

install(EXPORT suspensionTargets NAMESPACE suspension:: DESTINATION ${SUSPENSION_CMAKE_DIR})
install(EXPORT suspensionCommonTargets NAMESPACE suspension:: DESTINATION ${SUSPENSION_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/suspensionConfig.cmake.in
  ${PROJECT_BINARY_DIR}/suspensionConfig.cmake INSTALL_DESTINATION ${SUSPENSION_CMAKE_DIR}
  PATH_VARS SUSPENSION_TABLES_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/suspensionConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/suspensionConfig.cmake
              ${PROJECT_BINARY_DIR}/suspensionConfigVersion.cmake
        DESTINATION ${SUSPENSION_CMAKE_DIR})
# suspension/version.hpp: the version, commit and build date of the installed suspension
# (frac1d prints them with --version; hdf5's provenance writes them into every file).
install(FILES ${PROJECT_BINARY_DIR}/generated/suspension/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/suspension)

file(RELATIVE_PATH SUSPENSION_PC_UP "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(${PROJECT_SOURCE_DIR}/cmake/suspension.pc.in
               ${PROJECT_BINARY_DIR}/suspension.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/suspension.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tables/ DESTINATION ${SUSPENSION_TABLES_DIR}
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.csv" PATTERN "*.h5" PATTERN "*.md" PATTERN "*.png")
