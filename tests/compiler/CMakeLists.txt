optio_test(compiler DEPS optio_compiler optio_planner)
add_subdirectory(cli)
