# optio_module(NAME DEPS ...): one static library per folder under src/,
# sources globbed so adding a file needs no CMake edit. Includes are rooted at
# src/, so `#include "planner/search.h"` reads like a path in the architecture.
function(optio_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  add_library(optio_${name} STATIC ${sources})
  target_include_directories(optio_${name} PUBLIC "${PROJECT_SOURCE_DIR}/src")
  target_link_libraries(optio_${name} PUBLIC ${ARG_DEPS} PRIVATE optio_warnings ${ARG_PRIVATE_DEPS})
endfunction()
