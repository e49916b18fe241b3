optio_test(pddl DEPS optio_pddl)
# The `optio pddl ...` commands, run as real processes.
add_subdirectory(cli)
