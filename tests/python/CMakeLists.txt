# The Python package's tests (pytest from Debian), run against build/python.
# In an ASan tree the interpreter (Debian's, not instrumented) gets the sanitizer runtime
# preloaded (cmake/Sanitizers.cmake); leaks are not checked there, as the interpreter keeps
# its objects to the end. TSan trees leave the Python tests out.
if(NOT DUET_BUILD_PYTHON OR (DUET_SANITIZE AND NOT DUET_SANITIZER_PRELOAD))
  return()
endif()
set(duet_python_env
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "DUET_BIN=$<TARGET_FILE:duet_cli>"
  "DUET_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
# Sanitized planning runs 50 to 70 times slower (python.api: 12 s Release, 831 s ASan + UBSan):
# there the tests that plan many scenes plan fewer (DUET_E2E_LIGHT, as tests/cli).
if(DUET_SANITIZER_PRELOAD)
  list(APPEND duet_python_env "LD_PRELOAD=${DUET_SANITIZER_PRELOAD}"
    "ASAN_OPTIONS=halt_on_error=1:detect_leaks=0:abort_on_error=1" "DUET_E2E_LIGHT=1")
  set(duet_example_args_benchmark_loop --scenes 2)
endif()
math(EXPR duet_python_timeout "600 * ${DUET_TIMEOUT_SCALE}")
foreach(name api errors trajectory threads schema)
  add_test(NAME python.${name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python.${name} PROPERTIES TIMEOUT ${duet_python_timeout}
    ENVIRONMENT "${duet_python_env}")
endforeach()
add_test(NAME python.batch COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
  ${CMAKE_CURRENT_SOURCE_DIR}/test_batch.py)
# Dask workers of its own: alone on the machine's two cores.
math(EXPR duet_python_batch_timeout "900 * ${DUET_TIMEOUT_SCALE}")
set_tests_properties(python.batch PROPERTIES TIMEOUT ${duet_python_batch_timeout} RUN_SERIAL TRUE
  ENVIRONMENT "${duet_python_env}")
math(EXPR duet_example_timeout "300 * ${DUET_TIMEOUT_SCALE}")
foreach(example plan_scene plot_trajectories benchmark_loop)
  add_test(NAME python.example.${example}
    COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/${example}.py
      --out ${CMAKE_CURRENT_BINARY_DIR}/example_${example} ${duet_example_args_${example}})
  set_tests_properties(python.example.${example} PROPERTIES TIMEOUT ${duet_example_timeout}
    ENVIRONMENT "${duet_python_env};MPLBACKEND=Agg")
endforeach()
add_test(NAME python.install COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR}
  -DPYTHON=${Python_EXECUTABLE} -DPYTHON_DIR=${DUET_PYTHON_INSTALL_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(python.install PROPERTIES TIMEOUT ${duet_python_timeout}
  ENVIRONMENT "${duet_python_env}")
