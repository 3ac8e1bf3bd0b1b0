cmake_minimum_required(VERSION 3.22)
project(invoc VERSION 0.1.0 LANGUAGES CXX)

# Layers (docs/architecture.md), arrows downward only:
#   core <- models <- costs <- formulation <- problems <- dsl <- pipeline <- report <- app ;
#   core <- solvers (only solvers talks to Ipopt, NLopt, SuiteSparse).
option(INVOC_BUILD_TESTS "Build the test suite" ON)
option(INVOC_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)
option(INVOC_WITH_MPI "Build MPI sweeps when MPI is found" ON)
option(INVOC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(INVOC_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; docs/robustness.md)" OFF)
option(INVOC_WERROR "Warnings are errors (-Werror with -Wall -Wextra): on in CI (.ci/run, scripts/ci-sanitize.sh), off for users, whose newer compilers may warn anew" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Numerical tests run many times slower unoptimised.
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# The Python module (python/) links the static layer libraries into a shared object, so with
# INVOC_PYTHON every library is position-independent code: one build serves the programs and the
# module. -fno-semantic-interposition lets gcc inline and call a library's own global functions
# directly, as it does without -fPIC (nothing interposes them: the libraries are static).
option(INVOC_PYTHON "Build the Python module invoc (python/) when pybind11 is found" ON)
if(INVOC_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)
if(INVOC_WERROR)
  add_compile_options(-Werror)
endif()
if(INVOC_SANITIZE)
  # -fno-sanitize-recover: a UBSan finding aborts the test instead of printing and passing.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(INVOC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "INVOC_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Coverage instrumentation for every library; the fuzz targets link libFuzzer's main
  # (-fsanitize=fuzzer, tests/fuzz/CMakeLists.txt). Other executables get the sanitizer
  # runtime's default coverage callbacks.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)

# Every target includes from the project root: #include "core/expr.h".
set(INVOC_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
set(INVOC_MODEL_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models/data")

add_subdirectory(core)
add_subdirectory(models)
add_subdirectory(costs)
add_subdirectory(formulation)
add_subdirectory(solvers)
add_subdirectory(problems)
add_subdirectory(dsl)
add_subdirectory(pipeline)
add_subdirectory(report)
add_subdirectory(app)

# The Python module `invoc` (python/, docs/python.md), when pybind11 is found. Debian's python3
# by default (Debian packages pybind11 and numpy for it): -DPython3_EXECUTABLE=... for another.
if(INVOC_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 or Python 3 development files not found: the Python module is not built")
  endif()
endif()

if(INVOC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The C++ examples (examples/identify_weights.cc: the in-process API), after the tests so that
# their check registers with CTest.
option(INVOC_BUILD_EXAMPLES "Build the C++ programs of examples/" ON)
if(INVOC_BUILD_EXAMPLES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
if(INVOC_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is not built")
  endif()
endif()
