optio_test(core DEPS optio_core)
