# The `optio` program: a thin front-end; each module contributes its commands
# in its own *_commands.cpp file here.
file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(optio ${cli_sources})
target_link_libraries(optio PRIVATE optio_warnings optio_server optio_service optio_executor optio_compiler optio_planner
  optio_pddl CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
