optio_module(planner DEPS optio_pddl Threads::Threads)
