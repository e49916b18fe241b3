optio_test(pddl DEPS optio_pddl)
