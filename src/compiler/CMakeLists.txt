optio_module(compiler DEPS optio_usecase optio_pddl optio_rules)
