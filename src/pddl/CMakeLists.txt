optio_module(pddl DEPS optio_core)
