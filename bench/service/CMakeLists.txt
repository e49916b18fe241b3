# The robot service: missions accepted and scheduled per second for 100 simulated robots, request to first
# command (p50, p99), memory over a simulated week.
add_executable(bench_service bench_service.cpp)
target_link_libraries(bench_service PRIVATE optio_warnings optio_service optio_executor optio_robot optio_usecase)
target_compile_definitions(bench_service PRIVATE OPTIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_service PRIVATE "${PROJECT_SOURCE_DIR}/bench/executor")
