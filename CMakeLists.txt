cmake_minimum_required(VERSION 3.25)
project(optio VERSION 0.1.0 DESCRIPTION "Draw what a social robot does; Optio plans and runs it" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(OPTIO_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OPTIO_BUILD_BENCH "Build the benchmark drivers under bench/" ON)
option(OPTIO_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(OPTIO_WERROR "Treat warnings as errors" OFF)

# The full IPC benchmark set: optional input of bench/ and of the tests that go
# beyond the in-repo corpus (tests/corpus); they skip, saying so, without it.
# Default: ../shared/benchmarks beside the source tree, when it exists.
set(optio_default_benchmarks "")
if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/../shared/benchmarks")
  get_filename_component(optio_default_benchmarks "${CMAKE_CURRENT_SOURCE_DIR}/../shared/benchmarks" ABSOLUTE)
endif()
set(OPTIO_BENCHMARKS_DIR "${optio_default_benchmarks}" CACHE PATH
    "Folder of the full benchmark set (<domain>/domain.pddl, instance-N.pddl); empty: none")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(build_types)
include(warnings)
include(sanitizers)
include(dependencies)
include(version_stamp)

add_subdirectory(src)

if(OPTIO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OPTIO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(OPTIO_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
