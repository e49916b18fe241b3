optio_module(server DEPS optio_executor optio_compiler optio_planner PRIVATE_DEPS PkgConfig::HTTPLIB nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
