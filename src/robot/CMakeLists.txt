optio_module(robot DEPS optio_core Threads::Threads PRIVATE_DEPS nlohmann_json::nlohmann_json PkgConfig::MOSQUITTO yaml-cpp)
add_subdirectory(ice)  # the Ice link, only when ZeroC Ice is installed (see ice/CMakeLists.txt)
