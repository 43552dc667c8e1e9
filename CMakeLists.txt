cmake_minimum_required(VERSION 3.20)
project(mlslice VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(MLSLICE_BUILD_TESTS "Build the Catch2 tests" ON)
option(MLSLICE_BUILD_BENCH "Build bench/ (CGAL Poisson comparison; slow to compile)" OFF)
option(MLSLICE_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; scripts/fuzz.sh)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
if(MLSLICE_BUILD_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(toolpath)
add_subdirectory(apps)

# bench/: the corpus tool always with the tests (a ctest runs four corpus parts), the
# Poisson benchmark only with MLSLICE_BUILD_BENCH.
if(MLSLICE_BUILD_BENCH OR MLSLICE_BUILD_TESTS)
  add_subdirectory(bench)
endif()

if(MLSLICE_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(MLSLICE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
