# Decision latency of the executor: from a variable update to the next command sent.
add_executable(bench_executor_latency bench_decision_latency.cpp)
target_link_libraries(bench_executor_latency PRIVATE optio_warnings optio_executor optio_robot optio_pddl optio_rules)
target_compile_definitions(bench_executor_latency PRIVATE OPTIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Where a replan's time goes on the large generated task (planner steps timed alone).
add_executable(bench_replan_parts bench_replan_parts.cpp)
target_link_libraries(bench_replan_parts PRIVATE optio_warnings optio_planner optio_pddl)
# Decision latency on the search over halls (re-grounding on every miss), generated at any size,
# against fresh planning of the same belief.
add_executable(bench_search_latency bench_search_latency.cpp)
target_link_libraries(bench_search_latency PRIVATE optio_warnings optio_executor optio_compiler optio_robot optio_pddl
                                                   optio_usecase)
target_compile_definitions(bench_search_latency PRIVATE OPTIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
