# The Ice link (RoboComp style) against real parts: an Ice communicator serving
# the agent on a free loopback port, in-process and as `optio robot sim --ice`.
# Built only when ZeroC Ice is installed (src/robot/ice/CMakeLists.txt).
if(OPTIO_ICE_FOUND)
  optio_test(robot_ice DEPS optio_robot)
  # Shared helpers: wait_until, free_port, Child, EventLog, EchoRobot.
  target_include_directories(test_robot_ice PRIVATE "${PROJECT_SOURCE_DIR}/tests/robot/links")
  target_compile_definitions(test_robot_ice PRIVATE MOSQUITTO_BINARY="/usr/sbin/mosquitto")
  # test_ice_cli.cpp runs the optio binary.
  add_dependencies(test_robot_ice optio)
else()
  message(STATUS "tests/robot/ice: skipped (no ZeroC Ice)")
endif()
