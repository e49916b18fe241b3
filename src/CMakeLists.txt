include(module)

# The dependency graph, written down. Arrows point one way:
#   cli, server -> executor -> planner -> pddl -> core
#               -> compiler -> usecase -> rules -> core
#   executor -> robot (links: simulator, process, MQTT)
#   cli -> service -> executor (missions on request and on schedule, beside the server)
add_subdirectory(core)
add_subdirectory(pddl)
add_subdirectory(planner)
add_subdirectory(rules)
add_subdirectory(usecase)
add_subdirectory(compiler)
add_subdirectory(robot)
add_subdirectory(executor)
add_subdirectory(service)
add_subdirectory(server)
add_subdirectory(cli)
