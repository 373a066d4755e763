# suspension: effective viscosity of fluid-proppant slurries by particle simulation
# (Kuzkin, Krivtsov & Linkov, arXiv:1310.2720), the closures fitted to it, and a PKN
# fracture demo that uses them.
cmake_minimum_required(VERSION 3.25)
project(suspension VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Effective viscosity of fluid-proppant slurries: particle simulation, closures, PKN demo")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
# No contraction of a * b + c into an FMA anywhere: the SIMD pair kernels (particles/, methods/sph/)
# promise the same bits in every instruction-set build, which the identity tests check. GCC in
# ISO mode (CMAKE_CXX_EXTENSIONS OFF) does not contract; clang does by default (-ffp-contract=on).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(SUSPENSION_IS_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(SUSPENSION_BUILD_TESTS "Build the test suite" ${SUSPENSION_IS_TOP_LEVEL})
option(SUSPENSION_INSTALL "Generate the install rules" ${SUSPENSION_IS_TOP_LEVEL})
option(SUSPENSION_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SUSPENSION_NATIVE "Tune for this CPU (-march=native); off for portable binaries" OFF)
option(SUSPENSION_FUZZ "Build the libFuzzer targets of tests/fuzz with ASan + UBSan (clang only; own build folder)" OFF)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
# Installed binaries find the installed libraries wherever the tree is put.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(SuspensionWarnings)
include(SuspensionLibrary)
if(SUSPENSION_FUZZ)
  # Every in-tree target is instrumented for coverage (fuzzer-no-link) and the sanitizers;
  # the fuzz executables link libFuzzer itself (tests/fuzz/CMakeLists.txt).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SUSPENSION_FUZZ needs clang (libFuzzer): configure a separate build folder with "
                        "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ (Debian: clang, libfuzzer-14-dev)")
  endif()
  target_compile_options(suspension_warnings INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g)
  target_link_options(suspension_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Dependencies: all from Debian's packages (.ci/packages), never downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(SUNDIALS REQUIRED)
find_package(CLI11 QUIET CONFIG)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

# Provenance compiled into every product: the commit and the build date.
include(SuspensionVersion)

add_subdirectory(libsuspension)
add_subdirectory(frac1d)
# The provenance header is current before anything that includes it compiles.
add_dependencies(suspension_common suspension_version)

if(SUSPENSION_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
elseif(SUSPENSION_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

if(SUSPENSION_INSTALL)
  include(SuspensionInstall)
endif()
