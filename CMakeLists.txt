cmake_minimum_required(VERSION 3.25)
project(heddle VERSION 0.1.0 LANGUAGES CXX)

# Heddle: finite element reference and reduced screener for Jacquard harness congestion.
# One library per top-level folder (heddle::core, heddle::full, heddle::reduced, heddle::training),
# one executable `heddle` at the top of the build tree.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

option(HEDDLE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEDDLE_BUILD_TESTS "Build the Catch2 test executables" ON)
option(HEDDLE_BUILD_BENCH "Build the benchmark commands in bench/" ON)
option(HEDDLE_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; docs/fuzzing.md)" OFF)
# -march=native: the compiler may use every instruction of the building machine's CPU (AVX-512 on
# the dev machine: interlock-28's whole card in 0.95 of the time, docs/benchmarks.md), but the
# binary then runs only on CPUs that have them. Off by default; the sanitizer build never has it.
option(HEDDLE_NATIVE "Optimize for the building machine's CPU (-march=native)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spectra REQUIRED)
find_package(NLopt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(SuiteSparse REQUIRED COMPONENTS CHOLMOD UMFPACK KLU)
find_package(Threads REQUIRED)

# Warnings and sanitizers as interface targets, linked by every target of the project.
add_library(heddle_warnings INTERFACE)
target_compile_options(heddle_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
add_library(heddle_sanitizers INTERFACE)
if(HEDDLE_SANITIZE)
  target_compile_options(heddle_sanitizers INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=undefined)
  target_link_options(heddle_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
# For every target of the build alike: Eigen's fixed-size objects take the vector width's
# alignment, so objects compiled with different -march would not agree on their layout.
if(HEDDLE_NATIVE AND NOT HEDDLE_SANITIZE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native HEDDLE_HAS_MARCH_NATIVE)
  if(HEDDLE_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
    # GCC 12's AVX-512 intrinsics initialize their undefined vectors from themselves, and every
    # inlined use raises a false -Wmaybe-uninitialized (GCC bug 105593, fixed in GCC 13): hundreds
    # through Eigen. The sanitizer build, which is portable, keeps the warning for our code.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      add_compile_options(-Wno-maybe-uninitialized)
    endif()
  endif()
endif()
add_library(heddle_options INTERFACE)
target_link_libraries(heddle_options INTERFACE heddle_warnings heddle_sanitizers)

add_subdirectory(src)
add_subdirectory(full)
add_subdirectory(reduced)
add_subdirectory(training)
add_subdirectory(src/cli)

if(HEDDLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEDDLE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HEDDLE_FUZZ)
  add_subdirectory(fuzz)
endif()
