# The `suspension` command: one executable, one subcommand per component. A component
# adds its command file and libraries with
#   set_property(GLOBAL APPEND PROPERTY SUSPENSION_APP_SOURCES <file.cpp>)
#   set_property(GLOBAL APPEND PROPERTY SUSPENSION_APP_LIBRARIES <target>)
# and the file registers itself with suspension::app::register_command (command.hpp).
get_property(app_sources GLOBAL PROPERTY SUSPENSION_APP_SOURCES)
get_property(app_libraries GLOBAL PROPERTY SUSPENSION_APP_LIBRARIES)
add_executable(suspension main.cpp command.cpp ${app_sources})
target_include_directories(suspension PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(suspension PRIVATE ${app_libraries} suspension::common CLI11::CLI11)
suspension_target_defaults(suspension)
# `suspension demo` finds the shipped closures of the source tree (tables/) and runs
# the frac1d executable built next to it.
target_compile_definitions(suspension PRIVATE SUSPENSION_SOURCE_TABLES="${PROJECT_SOURCE_DIR}/tables")
if(TARGET frac1d)
  add_dependencies(suspension frac1d)
endif()
if(SUSPENSION_INSTALL)
  install(TARGETS suspension RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
