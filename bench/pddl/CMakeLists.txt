# optio_pddl_bench: read+check speed and peak memory of the PDDL reader (see docs/benchmarks-pddl.md).
add_executable(optio_pddl_bench pddl_bench.cpp)
target_link_libraries(optio_pddl_bench PRIVATE optio_warnings optio_pddl)
