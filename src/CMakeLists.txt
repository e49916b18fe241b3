include(module)

# The dependency graph, written down. Arrows point one way:
#   cli, server -> executor -> planner -> pddl -> core
#               -> compiler -> usecase -> rules -> core
#   executor -> robot (links: simulator, process, MQTT)
add_subdirectory(core)
add_subdirectory(pddl)
add_subdirectory(planner)
add_subdirectory(rules)
add_subdirectory(usecase)
add_subdirectory(compiler)
add_subdirectory(robot)
add_subdirectory(executor)
add_subdirectory(server)
add_subdirectory(cli)
