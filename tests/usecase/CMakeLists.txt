optio_test(usecase DEPS optio_usecase)
