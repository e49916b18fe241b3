# Warnings live on an INTERFACE target that our own targets link; third-party
# headers and the global flags stay untouched.
add_library(optio_warnings INTERFACE)
target_compile_options(optio_warnings INTERFACE
  -Wall -Wextra -Wpedantic
  -Wnon-virtual-dtor -Wfloat-conversion -Wmissing-declarations
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> -Wcast-align -Wunused -Woverloaded-virtual
  -Wimplicit-fallthrough
  # -Wnull-dereference is left out: with GCC 12 at -O2 it fires inside libstdc++ inlines only.
  # GCC 12's -Wrestrict misfires on libstdc++ string concatenation (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(OPTIO_WERROR)
  target_compile_options(optio_warnings INTERFACE -Werror)
endif()
