# Sanitizer and fuzzing builds (docs/hardening.md).
#   -DDUET_SANITIZE=address,undefined   ASan + UBSan (halting on the first report)
#   -DDUET_SANITIZE=thread              TSan
#   -DDUET_FUZZ=ON                      libFuzzer targets (Clang); every object gets coverage
#                                       instrumentation, tests/fuzz runs each target for
#                                       DUET_FUZZ_SECONDS in ctest
set(DUET_SANITIZE "" CACHE STRING "Sanitizers to build with (address,undefined or thread)")
option(DUET_FUZZ "Build the libFuzzer targets (needs Clang and libfuzzer-*-dev)" OFF)

# Sanitized code runs 10 to 80 times slower (ASan + UBSan at -O1 with Eigen's assertions on:
# `duet plan experiment2.yaml --planner rrtconnect` 0.35 s -> 26 s user): its gtest cases get ten
# times the Release timeout.
set(DUET_TEST_TIMEOUT 300)
if(DUET_SANITIZE)
  set(DUET_TEST_TIMEOUT 3000)
  if(DUET_SANITIZE MATCHES "thread" AND DUET_SANITIZE MATCHES "address")
    message(FATAL_ERROR "DUET_SANITIZE: thread cannot be combined with address")
  endif()
  set(DUET_SANITIZE_FLAGS -fsanitize=${DUET_SANITIZE} -fno-omit-frame-pointer)
  if(DUET_SANITIZE MATCHES "undefined")
    list(APPEND DUET_SANITIZE_FLAGS -fno-sanitize-recover=all)
  endif()
  add_compile_options(${DUET_SANITIZE_FLAGS})
  add_link_options(${DUET_SANITIZE_FLAGS})
endif()

if(DUET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DUET_FUZZ needs Clang (CXX=clang++-14), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
