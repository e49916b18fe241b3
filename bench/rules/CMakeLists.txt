# optio_rules_bench: rule reading/writing speed and runtime latency (see docs/benchmarks-rules.md).
add_executable(optio_rules_bench rules_bench.cpp)
target_link_libraries(optio_rules_bench PRIVATE optio_warnings optio_rules optio_usecase)
target_compile_definitions(optio_rules_bench PRIVATE OPTIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
