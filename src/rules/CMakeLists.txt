optio_module(rules DEPS optio_core)
