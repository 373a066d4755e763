# Project-wide compile flags, applied through one interface target so that every
# in-tree target gets the same warnings (and the sanitizers when asked for).
add_library(suspension_warnings INTERFACE)
target_compile_options(suspension_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
  $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Wpedantic>)
# GCC 12 reports bogus -Wrestrict on std::string concatenation inside libstdc++
# (GCC bug 105329); it is not about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(suspension_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
endif()
if(SUSPENSION_NATIVE)
  target_compile_options(suspension_warnings INTERFACE -march=native)
endif()
if(SUSPENSION_SANITIZE)
  target_compile_options(suspension_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(suspension_warnings INTERFACE -fsanitize=address,undefined)
endif()
# Helper: suspension_target_defaults(<target>) gives a target the project flags.
function(suspension_target_defaults target)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:suspension_warnings>)
endfunction()
