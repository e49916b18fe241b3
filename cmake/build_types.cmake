# Accept only the build types we test; a typo must not silently give an unoptimised build.
set(OPTIO_BUILD_TYPES Debug Release RelWithDebInfo)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(NOT CMAKE_BUILD_TYPE IN_LIST OPTIO_BUILD_TYPES)
  message(FATAL_ERROR "Unknown CMAKE_BUILD_TYPE '${CMAKE_BUILD_TYPE}'; use one of: ${OPTIO_BUILD_TYPES}")
endif()
