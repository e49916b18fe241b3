# libFuzzer targets: every fuzz/<name>_fuzzer.cpp becomes target <name>_fuzzer,
# built with clang and -fsanitize=fuzzer,address,undefined. fuzz/run.sh
# configures a separate clang build (build-fuzz) that also instruments the
# libraries (-fsanitize=fuzzer-no-link,...), then runs each target from its
# seed corpus fuzz/corpus/<name>/ after replaying fuzz/regressions/<name>/*.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "OPTIO_BUILD_FUZZ needs clang (CXX=clang++); got ${CMAKE_CXX_COMPILER_ID}")
endif()
file(GLOB fuzzer_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_fuzzer.cpp")
set(OPTIO_FUZZ_TARGETS "")
foreach(source ${fuzzer_sources})
  get_filename_component(target ${source} NAME_WE)
  add_executable(${target} ${source})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE optio_pddl optio_rules optio_usecase optio_robot)
  # The service's YAML readers (schedule.yaml, service.yaml): their properties are
  # in service_yaml_properties.cpp, which tests/fuzz replays in CTest.
  if(target MATCHES "^(schedule_reader|service_config)_fuzzer$")
    target_sources(${target} PRIVATE service_yaml_properties.cpp)
    target_link_libraries(${target} PRIVATE optio_service nlohmann_json::nlohmann_json)
  endif()
  list(APPEND OPTIO_FUZZ_TARGETS ${target})
endforeach()
# `cmake --build build-fuzz --target fuzz_all` builds every fuzzer and nothing else.
add_custom_target(fuzz_all DEPENDS ${OPTIO_FUZZ_TARGETS})

# The studio's HTTP handler (fuzz/server_handler.cpp, not *_fuzzer.cpp: it needs
# the server and the examples, so it is declared on its own).
add_executable(server_handler_fuzzer server_handler.cpp)
target_compile_options(server_handler_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
target_link_options(server_handler_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_compile_definitions(server_handler_fuzzer PRIVATE OPTIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(server_handler_fuzzer PRIVATE optio_server nlohmann_json::nlohmann_json)
add_dependencies(fuzz_all server_handler_fuzzer)
