optio_module(robot DEPS optio_core Threads::Threads PRIVATE_DEPS nlohmann_json::nlohmann_json PkgConfig::MOSQUITTO yaml-cpp)
