optio_module(executor DEPS optio_planner optio_compiler optio_robot PRIVATE_DEPS SQLite::SQLite3 nlohmann_json::nlohmann_json)
