# Remote robot links against real parts: a mosquitto broker started per test
# on a free loopback port, child-process bridges, the example bridges.
optio_test(robot_links DEPS optio_robot nlohmann_json::nlohmann_json)
target_compile_definitions(test_robot_links PRIVATE MOSQUITTO_BINARY="/usr/sbin/mosquitto")
# test_cli_and_bridges, test_fleet and test_credentials run the optio binary.
add_dependencies(test_robot_links optio)
