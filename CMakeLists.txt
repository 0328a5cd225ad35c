cmake_minimum_required(VERSION 3.18)
project(wedge_triax VERSION 0.1.0 LANGUAGES CXX)

# Release by default: every figure quoted in the README is for an optimised build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WEDGE_NATIVE "Optimise for the building machine (-march=native)" ON)
option(WEDGE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(WEDGE_BUILD_BENCH "Build the benchmarks" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer: any report aborts the program (a failed test).
option(WEDGE_SANITIZE "Build with -fsanitize=address,undefined" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(WEDGE_NATIVE)
  add_compile_options($<$<CONFIG:Release>:-march=native>)
endif()
if(WEDGE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# -O3 without -ffast-math: results stay IEEE-reproducible for a given binary.
string(REPLACE "-O2" "-O3" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# Before any add_subdirectory: examples and benchmarks register CTest runs of their own.
if(WEDGE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(dem)
# The deal.II membrane (a required dependency).
add_subdirectory(fem)
# The test protocol: stages, loading programs, the rigid cylinder (DEM only).
add_subdirectory(triaxial)
# The DEM-membrane coupling: the membrane as the lateral boundary.
add_subdirectory(coupling)
# The `triaxial` command line (deal.II ParameterHandler, HDF5).
add_subdirectory(app)
add_subdirectory(examples)

if(WEDGE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(WEDGE_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(docs)
endif()
