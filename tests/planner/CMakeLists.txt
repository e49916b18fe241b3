optio_test(planner DEPS optio_planner optio_pddl)
if(EXISTS "${PROJECT_SOURCE_DIR}/src/pddl/validator.cpp")
  target_compile_definitions(test_planner PRIVATE OPTIO_HAVE_PDDL_VALIDATOR=1)
endif()
# test_cli_plan.cpp runs the optio binary.
add_dependencies(test_planner optio)
