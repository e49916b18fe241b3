optio_test(compiler_cli DEPS nlohmann_json::nlohmann_json)
add_dependencies(test_compiler_cli optio)
