optio_module(planner DEPS optio_pddl Threads::Threads)
# The PDDL module's plan I/O, writer and validator land separately; use each one once it exists.
foreach(part validator writer plan)
  string(TOUPPER ${part} upper)
  if(EXISTS "${PROJECT_SOURCE_DIR}/src/pddl/${part}.cpp")
    target_compile_definitions(optio_planner PRIVATE OPTIO_HAVE_PDDL_${upper}=1)
  endif()
endforeach()
