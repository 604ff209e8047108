# Sanitizer and fuzzing builds (docs/hardening.md).
#   -DDUET_SANITIZE=address,undefined   ASan + UBSan (halting on the first report)
#   -DDUET_SANITIZE=thread              TSan
#   -DDUET_FUZZ=ON                      libFuzzer targets (Clang); every object gets coverage
#                                       instrumentation, tests/fuzz runs each target for
#                                       DUET_FUZZ_SECONDS in ctest
set(DUET_SANITIZE "" CACHE STRING "Sanitizers to build with (address,undefined or thread)")
option(DUET_FUZZ "Build the libFuzzer targets (needs Clang and libfuzzer-*-dev)" OFF)

# Sanitized code runs 10 to 80 times slower (ASan + UBSan at -O1 with Eigen's assertions on:
# `duet plan experiment2.yaml --planner rrtconnect` 0.35 s -> 26 s user): its tests get ten
# times the Release timeout (DUET_TIMEOUT_SCALE, for the other tests' timeouts too).
set(DUET_TIMEOUT_SCALE 1)
if(DUET_SANITIZE)
  set(DUET_TIMEOUT_SCALE 10)
  if(DUET_SANITIZE MATCHES "thread" AND DUET_SANITIZE MATCHES "address")
    message(FATAL_ERROR "DUET_SANITIZE: thread cannot be combined with address")
  endif()
  set(DUET_SANITIZE_FLAGS -fsanitize=${DUET_SANITIZE} -fno-omit-frame-pointer)
  if(DUET_SANITIZE MATCHES "undefined")
    list(APPEND DUET_SANITIZE_FLAGS -fno-sanitize-recover=all)
  endif()
  add_compile_options(${DUET_SANITIZE_FLAGS})
  add_link_options(${DUET_SANITIZE_FLAGS})
  # Debian's python3 is not instrumented, so a sanitized extension module needs the sanitizer
  # runtime preloaded into the interpreter (DUET_SANITIZER_PRELOAD, used by tests/python).
  # Clang links its runtime statically into executables and not at all into shared objects;
  # linking every target against the shared runtime gives the module the whole of it, UBSan's
  # C++ part included, and one runtime per process whatever loads what.
  if(DUET_SANITIZE MATCHES "address")
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-runtime-dir
        OUTPUT_VARIABLE duet_sanitizer_runtime_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
      # libFuzzer binaries keep the static runtime (DUET_STATIC_SANITIZER_RUNTIME): with the
      # shared one, clang 14 puts libstdc++ before it and ASan refuses to start.
      add_link_options(
        "$<$<NOT:$<BOOL:$<TARGET_PROPERTY:DUET_STATIC_SANITIZER_RUNTIME>>>:-shared-libsan>"
        "LINKER:-rpath,${duet_sanitizer_runtime_dir}")
      set(DUET_SANITIZER_PRELOAD
        "${duet_sanitizer_runtime_dir}/libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so")
    else()
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
        OUTPUT_VARIABLE DUET_SANITIZER_PRELOAD OUTPUT_STRIP_TRAILING_WHITESPACE)
    endif()
    if(NOT EXISTS "${DUET_SANITIZER_PRELOAD}")
      message(WARNING "no ASan runtime at '${DUET_SANITIZER_PRELOAD}': Python tests left out")
      unset(DUET_SANITIZER_PRELOAD)
    endif()
  endif()
endif()

math(EXPR DUET_TEST_TIMEOUT "300 * ${DUET_TIMEOUT_SCALE}")

if(DUET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DUET_FUZZ needs Clang (CXX=clang++-14), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
