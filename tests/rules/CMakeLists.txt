optio_test(rules DEPS optio_rules optio_usecase)
