# Robot links: MQTT command round trip (p50/p99) and the fleet (N robots, each
# with its own executor running the paper's use cases) on one broker.
# Reuses the test suite's broker launcher (a real mosquitto on a free port).
add_executable(bench_robot_links bench_robot_links.cpp)
target_link_libraries(bench_robot_links PRIVATE optio_warnings optio_robot optio_executor
  nlohmann_json::nlohmann_json)
target_include_directories(bench_robot_links PRIVATE "${PROJECT_SOURCE_DIR}/tests/robot/links")
target_compile_definitions(bench_robot_links PRIVATE MOSQUITTO_BINARY="/usr/sbin/mosquitto"
  OPTIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Ice link (RoboComp style): command round trip p50/p99, only when Ice is built.
if(OPTIO_ICE_FOUND)
  add_executable(bench_ice bench_ice.cpp)
  target_link_libraries(bench_ice PRIVATE optio_warnings optio_robot)
  target_include_directories(bench_ice PRIVATE "${PROJECT_SOURCE_DIR}/tests/robot/links")
  target_compile_definitions(bench_ice PRIVATE MOSQUITTO_BINARY="/usr/sbin/mosquitto")
endif()
