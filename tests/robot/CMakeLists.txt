# The simulated robot and scenarios (tests/robot/*.cpp); links (MQTT, process) in links/.
file(GLOB robot_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(robot_tests)
  optio_test(robot DEPS optio_robot)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/links/CMakeLists.txt")
  add_subdirectory(links)
endif()
