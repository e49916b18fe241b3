include(GoogleTest)

# optio_test(NAME SOURCES... DEPS ...): one GoogleTest binary per module folder.
function(optio_test name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE optio_warnings ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  # Benchmark PDDL: the corpus in tests/corpus, and the optional full set
  # (OPTIO_BENCHMARKS_DIR, overridable from the environment): support/benchmark_sets.h.
  target_include_directories(test_${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
  target_compile_definitions(test_${name} PRIVATE
    OPTIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OPTIO_BENCHMARKS_DIR="${OPTIO_BENCHMARKS_DIR}"
    OPTIO_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # The suites' own code at -O1 (the libraries they test stay at the build type's
  # level): their files compile a fifth faster, and a clean build is mostly them.
  target_compile_options(test_${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

add_subdirectory(core)
foreach(module pddl planner rules usecase compiler robot executor service server cli fuzz)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
