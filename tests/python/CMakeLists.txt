# The Python package's tests (pytest from Debian), run against build/python.
# Not under the sanitizers: Debian's Python is not instrumented, and an ASan + UBSan extension
# needs UBSan's C++ runtime (the dynamic-type checks), which clang 14 ships only as a static
# archive for executables (docs/hardening.md, "Session 7").
if(NOT DUET_BUILD_PYTHON OR DUET_SANITIZE)
  return()
endif()
set(duet_python_env
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "DUET_BIN=$<TARGET_FILE:duet_cli>"
  "DUET_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
foreach(name api errors trajectory threads schema)
  add_test(NAME python.${name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(python.${name} PROPERTIES TIMEOUT 600 ENVIRONMENT "${duet_python_env}")
endforeach()
add_test(NAME python.batch COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
  ${CMAKE_CURRENT_SOURCE_DIR}/test_batch.py)
# Dask workers of its own: alone on the machine's two cores.
set_tests_properties(python.batch PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE
  ENVIRONMENT "${duet_python_env}")
foreach(example plan_scene plot_trajectories benchmark_loop)
  add_test(NAME python.example.${example}
    COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/${example}.py
      --out ${CMAKE_CURRENT_BINARY_DIR}/example_${example})
  set_tests_properties(python.example.${example} PROPERTIES TIMEOUT 300
    ENVIRONMENT "${duet_python_env};MPLBACKEND=Agg")
endforeach()
add_test(NAME python.install COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR}
  -DPYTHON=${Python_EXECUTABLE} -DPYTHON_DIR=${DUET_PYTHON_INSTALL_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(python.install PROPERTIES TIMEOUT 600)
