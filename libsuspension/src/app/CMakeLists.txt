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
# `suspension demo` names the shipped production closure of the source tree (tables/, or
# the installed share/suspension/tables) and runs frac1d's default run as a library call
# (frac1d/include/suspension/frac1d/default_run.hpp): no frac1d executable, no shell.
target_compile_definitions(suspension PRIVATE SUSPENSION_SOURCE_TABLES="${PROJECT_SOURCE_DIR}/tables")
target_link_libraries(suspension PRIVATE suspension::frac1d_io)
if(SUSPENSION_INSTALL)
  install(TARGETS suspension RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
