cmake_minimum_required(VERSION 3.25)
project(marea VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: users run the solver, they do not debug it.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(MAREA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MAREA_BUILD_TESTS "Build the test suite" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOCore IOXML)
find_package(yaml-cpp REQUIRED)
find_package(Gmsh REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 REQUIRED)
find_package(muparser REQUIRED)
find_package(fmt REQUIRED)
# OpenMPI's C API for the domain decomposition (lib/parallel); a run on one process never starts MPI.
find_package(MPI REQUIRED COMPONENTS C)

# Warnings apply to our own targets only, never to third-party headers.
add_library(marea_warnings INTERFACE)
target_compile_options(marea_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(MAREA_SANITIZE)
  target_compile_options(marea_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(marea_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_compile_definitions(MAREA_VERSION="${PROJECT_VERSION}")

# Floating point the same on every machine: no fused multiply-add contracted behind the code's back
# (the pair loop's AVX2 and AVX-512 variants then give the baseline's result bit for bit), and
# sqrt without errno, so it is one instruction, also on four lanes. -Wno-psabi: the pair loop's
# vector values never cross a call between instruction sets (sph/PairLoopTargets.hpp), so GCC's
# note on their calling convention does not apply.
add_compile_options(-ffp-contract=off -fno-math-errno -Wno-psabi)

add_subdirectory(lib)
add_subdirectory(applications)

if(MAREA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
