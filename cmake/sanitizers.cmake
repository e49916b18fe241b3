# OPTIO_SANITIZE=address gives ASan+UBSan together; thread gives TSan alone
# (the two runtimes cannot be combined). Checked so a typo fails loudly.
set(OPTIO_SANITIZE "none" CACHE STRING "Sanitizer build: none, address (ASan+UBSan) or thread (TSan)")
set_property(CACHE OPTIO_SANITIZE PROPERTY STRINGS none address thread)
if(OPTIO_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(OPTIO_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT OPTIO_SANITIZE STREQUAL "none")
  message(FATAL_ERROR "OPTIO_SANITIZE must be none, address or thread (got '${OPTIO_SANITIZE}')")
endif()
