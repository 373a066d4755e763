# The test suite: one folder per component, each a GoogleTest executable registered
# with gtest_discover_tests, plus packaging tests (tests/install). Labels:
#   slow         longer physics runs (still part of the default suite, < 15 min in all)
#   no-sanitize  skipped in the sanitizer build of .ci/run (too slow under ASan)
include(GoogleTest)
function(suspension_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBRARIES} GTest::gtest GTest::gtest_main)
  # the shared test helpers: #include "support/temp_dir.hpp"
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  suspension_target_defaults(${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  # gtest_discover_tests keeps only the first element of a list-valued property, so
  # several labels are joined into one ("closure;no-sanitize" -> "closure-no-sanitize");
  # ctest's -L/-LE match labels as regular expressions, so -LE no-sanitize still works.
  string(REPLACE ";" "-" joined_labels "${T_LABELS}")
  if(joined_labels STREQUAL "")
    set(joined_labels "untagged")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${joined_labels}")
endfunction()

foreach(component common closure analysis pd sph channel campaign frac1d install faults fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
