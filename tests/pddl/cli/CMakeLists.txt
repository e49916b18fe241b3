optio_test(pddl_cli DEPS optio_pddl nlohmann_json::nlohmann_json)
add_dependencies(test_pddl_cli optio)
