# The Ice link (RoboComp style): Slice -> C++ (C++11 mapping) at build time,
# into a small library optio_robot_slice that optio_robot links privately.
# Built only when Debian's ZeroC Ice 3.7 is present (libzeroc-ice-dev,
# zeroc-ice-compilers); otherwise the `ice:` link reports it is unavailable.
#   -DOPTIO_WITH_ICE=AUTO (default: use Ice when found) | ON (require it) | OFF
set(OPTIO_WITH_ICE "AUTO" CACHE STRING "Build the Ice robot link: AUTO, ON or OFF")
set_property(CACHE OPTIO_WITH_ICE PROPERTY STRINGS AUTO ON OFF)
if(NOT OPTIO_WITH_ICE MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "OPTIO_WITH_ICE must be AUTO, ON or OFF (got '${OPTIO_WITH_ICE}')")
endif()

set(OPTIO_ICE_FOUND FALSE CACHE INTERNAL "Ice robot link built")
if(OPTIO_WITH_ICE STREQUAL "OFF")
  message(STATUS "Ice robot link: OFF (OPTIO_WITH_ICE=OFF)")
else()
  find_program(OPTIO_SLICE2CPP slice2cpp)
  find_path(OPTIO_ICE_INCLUDE_DIR Ice/Ice.h)
  find_library(OPTIO_ICE_LIBRARY Ice++11)
  if(OPTIO_SLICE2CPP AND OPTIO_ICE_INCLUDE_DIR AND OPTIO_ICE_LIBRARY)
    set(OPTIO_ICE_FOUND TRUE CACHE INTERNAL "Ice robot link built")
  else()
    set(ice_missing "")
    if(NOT OPTIO_SLICE2CPP)
      list(APPEND ice_missing "slice2cpp (zeroc-ice-compilers)")
    endif()
    if(NOT OPTIO_ICE_INCLUDE_DIR OR NOT OPTIO_ICE_LIBRARY)
      list(APPEND ice_missing "Ice/Ice.h and libIce++11 (libzeroc-ice-dev)")
    endif()
    list(JOIN ice_missing ", " ice_missing)
    if(OPTIO_WITH_ICE STREQUAL "ON")
      message(FATAL_ERROR "OPTIO_WITH_ICE=ON but ZeroC Ice is missing: ${ice_missing}")
    endif()
    message(STATUS "Ice robot link: OFF (missing ${ice_missing}; scripts/setup.sh installs them)")
  endif()
endif()

if(OPTIO_ICE_FOUND)
  message(STATUS "Ice robot link: ON (${OPTIO_SLICE2CPP})")
  set(slice "${CMAKE_CURRENT_SOURCE_DIR}/optio_robot.ice")
  set(generated_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
  set(generated "${generated_dir}/robot/ice/optio_robot.cpp" "${generated_dir}/robot/ice/optio_robot.h")
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -E make_directory "${generated_dir}/robot/ice"
    COMMAND ${OPTIO_SLICE2CPP} --include-dir robot/ice --output-dir "${generated_dir}/robot/ice" "${slice}"
    DEPENDS "${slice}"
    COMMENT "slice2cpp optio_robot.ice"
    VERBATIM)
  add_library(optio_robot_slice STATIC ${generated})
  # Generated code: no project warnings; its header is included as a system one.
  target_include_directories(optio_robot_slice SYSTEM PUBLIC "${generated_dir}" "${OPTIO_ICE_INCLUDE_DIR}")
  target_compile_definitions(optio_robot_slice PUBLIC ICE_CPP11_MAPPING)
  target_link_libraries(optio_robot_slice PUBLIC ${OPTIO_ICE_LIBRARY} Threads::Threads)
  target_link_libraries(optio_robot PRIVATE optio_robot_slice)
  target_compile_definitions(optio_robot PRIVATE OPTIO_HAVE_ICE=1)
endif()
