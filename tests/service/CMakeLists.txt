# The robot service: missions, arbitration, durability, `optio serve` (a real child process, real mosquitto).
optio_test(service DEPS optio_service optio_executor optio_robot optio_usecase optio_core PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
add_dependencies(test_service optio)
# The mosquitto of tests/robot/links/broker.h, started per test on a free loopback port.
target_compile_definitions(test_service PRIVATE MOSQUITTO_BINARY="/usr/sbin/mosquitto")
