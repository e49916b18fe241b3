# Planner benchmark (not a test): `cmake --build <dir> --target bench_planner`
# runs bench/planner/run_benchmarks.py with this build's optio (10 s per problem)
# over the full set OPTIO_BENCHMARKS_DIR (top-level CMakeLists.txt).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(benchmarks_argument "")  # none: the script's own default ($OPTIO_BENCHMARKS_DIR at run time)
  if(OPTIO_BENCHMARKS_DIR)
    set(benchmarks_argument --benchmarks "${OPTIO_BENCHMARKS_DIR}")
  endif()
  add_custom_target(bench_planner
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_benchmarks.py
            --optio $<TARGET_FILE:optio> ${benchmarks_argument}
            --time-limit 10 --csv ${CMAKE_CURRENT_BINARY_DIR}/planner-benchmarks.csv
    DEPENDS optio
    USES_TERMINAL)
endif()

add_executable(bench_planner_replanning replanning.cpp)
target_link_libraries(bench_planner_replanning PRIVATE optio_planner optio_warnings)
target_compile_definitions(bench_planner_replanning PRIVATE OPTIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The videocall at use-case scale (issue 16): PDDL generator for bench/planner/scale.py.
add_executable(bench_planner_scale_videocall scale_videocall.cpp)
target_link_libraries(bench_planner_scale_videocall PRIVATE optio_warnings)
