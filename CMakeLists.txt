# granular — continuum and particle solver for dense granular media.
#
# One static library per module (src/<module>, include/granular/<module>),
# one executable (`granular`), one Catch2 test executable per module
# (tests/<module>), benchmarks in bench/. Sources are collected per module
# folder, so adding a file to a module needs no edit here.
cmake_minimum_required(VERSION 3.16)

# deal.II must be found before project() so that it can set the compiler.
find_package(deal.II 9.4 QUIET HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR} /usr/share/cmake/deal.II)
if(NOT deal.II_FOUND)
  message(FATAL_ERROR
    "deal.II 9.4 was not found. Install it with\n"
    "    apt-get install libdeal.ii-dev\n"
    "(or run scripts/setup.sh), or point DEAL_II_DIR at an installation.")
endif()
deal_ii_initialize_cached_variables()

project(granular VERSION 0.1.0 LANGUAGES CXX C)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

include(GranularRequire)
granular_require_features()           # Trilinos, p4est, MPI, SUNDIALS, HDF5 in deal.II
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(FFTW REQUIRED)
find_package(VoroPlusPlus REQUIRED)
find_package(Threads REQUIRED)

include(GranularVersion)              # generates version.cc with the git hash
include(GranularModules)              # granular_add_module(), granular_add_tests()

add_subdirectory(src)

option(GRANULAR_BUILD_TESTS "Build the Catch2 test suite" ON)
if(GRANULAR_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

option(GRANULAR_BUILD_BENCH "Build the benchmarks in bench/" ON)
if(GRANULAR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
