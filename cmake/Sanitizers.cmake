# Instrumented builds that find bugs, each in a build tree of its own:
# - AERIAL_LIFT_SANITIZE=address,undefined (any -fsanitize= list) builds every target, the test
#   suite too, with those sanitizers; a report stops the program (scripts/sanitize.sh).
# - AERIAL_LIFT_FUZZ=ON (clang only) adds libFuzzer's coverage to every target, AddressSanitizer and
#   UndefinedBehaviorSanitizer unless AERIAL_LIFT_SANITIZE says otherwise, and builds the fuzz
#   targets of fuzz/ (scripts/fuzz.sh).
set(AERIAL_LIFT_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
option(AERIAL_LIFT_FUZZ "Build the libFuzzer targets of fuzz/ (clang)" OFF)

if(AERIAL_LIFT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AERIAL_LIFT_FUZZ needs clang: -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT AERIAL_LIFT_SANITIZE)
    set(AERIAL_LIFT_SANITIZE address,undefined)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(AERIAL_LIFT_SANITIZE)
  add_compile_options(-fsanitize=${AERIAL_LIFT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${AERIAL_LIFT_SANITIZE})
  if(AERIAL_LIFT_SANITIZE MATCHES "undefined")
    # The vptr check alone may recover, so that scripts/ubsan.supp can silence the downcasts inside
    # CGAL's arrangements (UBSAN_OPTIONS=halt_on_error=1 still stops at every other report).
    add_compile_options(-fsanitize-recover=vptr)
  endif()
endif()
