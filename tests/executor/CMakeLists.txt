# The executor against the simulated robot: loop, monitoring, replanning, fallback, trace, history, CLI.
optio_test(executor DEPS optio_executor optio_robot optio_usecase optio_rules optio_pddl)
# test_cli.cpp runs the real `optio` program as a child process.
add_dependencies(test_executor optio)
