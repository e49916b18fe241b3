# Benchmark drivers: every bench/<area>/ with a CMakeLists.txt (script-only areas have none).
file(GLOB bench_areas LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT bench_areas)
foreach(area IN LISTS bench_areas)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()
