optio_module(usecase DEPS optio_core optio_rules PRIVATE_DEPS yaml-cpp)
