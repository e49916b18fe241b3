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
  target_link_libraries(${target} PRIVATE optio_pddl optio_rules optio_usecase)
  list(APPEND OPTIO_FUZZ_TARGETS ${target})
endforeach()
# `cmake --build build-fuzz --target fuzz_all` builds every fuzzer and nothing else.
add_custom_target(fuzz_all DEPENDS ${OPTIO_FUZZ_TARGETS})
