# Install rules for the CMake package (find_package(suspension CONFIG)) and the
# pkg-config file. Component CMakeLists add their targets to the export set
# `suspensionTargets` with install(TARGETS ... EXPORT suspensionTargets ...).
include(CMakePackageConfigHelpers)
set(SUSPENSION_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/suspension)

install(EXPORT suspensionTargets NAMESPACE suspension:: DESTINATION ${SUSPENSION_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/suspensionConfig.cmake.in
  ${PROJECT_BINARY_DIR}/suspensionConfig.cmake INSTALL_DESTINATION ${SUSPENSION_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/suspensionConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/suspensionConfig.cmake
              ${PROJECT_BINARY_DIR}/suspensionConfigVersion.cmake
        DESTINATION ${SUSPENSION_CMAKE_DIR})

file(RELATIVE_PATH SUSPENSION_PC_UP "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(${PROJECT_SOURCE_DIR}/cmake/suspension.pc.in
               ${PROJECT_BINARY_DIR}/suspension.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/suspension.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tables/ DESTINATION ${CMAKE_INSTALL_DATADIR}/suspension/tables
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.csv" PATTERN "*.h5" PATTERN "*.md" PATTERN "*.png")
