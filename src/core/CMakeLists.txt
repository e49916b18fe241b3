optio_module(core)
add_dependencies(optio_core optio_version_stamp)
target_sources(optio_core PRIVATE ${OPTIO_VERSION_CPP})
