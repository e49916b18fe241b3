optio_module(compiler DEPS optio_usecase optio_pddl optio_rules PRIVATE_DEPS nlohmann_json::nlohmann_json)
