add_executable(bench_compiler bench_compiler.cpp)
target_link_libraries(bench_compiler PRIVATE optio_warnings optio_compiler)
target_compile_definitions(bench_compiler PRIVATE OPTIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
