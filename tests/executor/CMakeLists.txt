# The executor against the simulated robot: loop, monitoring, replanning, fallback, trace, history, CLI.
optio_test(executor DEPS optio_executor optio_robot optio_usecase optio_rules optio_pddl)
