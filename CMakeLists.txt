cmake_minimum_required(VERSION 3.25)
# C is enabled because HDF5's C component does not configure in a CXX-only project.
project(lubdyn VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(LUBDYN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LUBDYN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LUBDYN_FUZZ "Build the libFuzzer target of the config parser (needs clang)" OFF)
# Diagnostics only (validation/bench/cg_spectrum.sh, cg_start_residual.sh): the near-contact
# CG writes each iteration's step lengths alpha and beta to stderr, from which the spectrum of
# the preconditioned matrix is estimated, and each solve's first residual and iterations; the
# one-thread assembly writes the pairs that crossed the lubrication cutoff. Off in every normal build.
option(LUBDYN_TRACE_CG "Diagnostics: the near-contact CG's alpha/beta per iteration, first residual and iterations per solve, and the assembly's cutoff crossings, on stderr" OFF)
if(LUBDYN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for the fuzzer throughout the core
endif()
if(LUBDYN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS cvode nvecserial sunnonlinsolfixedpoint)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SuiteSparse REQUIRED)
find_package(HDF5 1.10 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# CHOLMOD's supernodal factorisation needs an optimised BLAS; we link OpenBLAS directly so that
# its thread count can be set from the program (openblas_set_num_threads).
find_library(OPENBLAS_LIBRARY NAMES openblas REQUIRED)

set(LUBDYN_WARNINGS -Wall -Wextra -Wpedantic)

add_subdirectory(src)
add_subdirectory(bench)
if(LUBDYN_FUZZ)
  add_subdirectory(fuzz)
endif()

if(LUBDYN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED CONFIG)
  add_subdirectory(tests)
  add_subdirectory(validation)
endif()
