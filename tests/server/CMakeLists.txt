optio_test(server DEPS optio_server PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
# The fuzz target's property checks replay its seeds and saved crashes in CTest
# (test_fuzz_regressions.cpp); its LLVMFuzzerTestOneInput is simply unused here.
target_sources(test_server PRIVATE "${PROJECT_SOURCE_DIR}/fuzz/server_handler.cpp")
# The runs tests start the real `optio` (a CLI run, a studio to kill).
add_dependencies(test_server optio)
# test_runs_cli_over_mqtt.cpp starts a real mosquitto (tests/robot/links/broker.h).
target_compile_definitions(test_server PRIVATE MOSQUITTO_BINARY="/usr/sbin/mosquitto")
