# The Python module `suspension` (pybind11, Debian's pybind11-dev) over the C++ closure API.
# Installed as the package <prefix>/lib/python3/dist-packages/suspension (__init__.py and the
# extension _suspension), importable with PYTHONPATH=<prefix>/lib/python3/dist-packages.
# The extension finds libsuspension_closure.so through a relative RPATH.
pybind11_add_module(suspension_python MODULE module.cpp)
set_target_properties(suspension_python PROPERTIES
  OUTPUT_NAME _suspension
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/suspension)
target_link_libraries(suspension_python PRIVATE suspension::closure)
target_include_directories(suspension_python PRIVATE ${PROJECT_BINARY_DIR}/generated)
configure_file(__init__.py ${PROJECT_BINARY_DIR}/python/suspension/__init__.py COPYONLY)

set(SUSPENSION_PYTHON_INSTALL_DIR lib/python3/dist-packages/suspension)
file(RELATIVE_PATH python_to_lib "/p/${SUSPENSION_PYTHON_INSTALL_DIR}" "/p/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(suspension_python PROPERTIES INSTALL_RPATH "$ORIGIN/${python_to_lib}")
if(SUSPENSION_INSTALL)
  install(TARGETS suspension_python LIBRARY DESTINATION ${SUSPENSION_PYTHON_INSTALL_DIR})
  install(FILES __init__.py DESTINATION ${SUSPENSION_PYTHON_INSTALL_DIR})
endif()
