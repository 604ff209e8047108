# cmake --install into a scratch prefix, then Debian's python3 (no PYTHONPATH into the build tree)
# imports duet from the prefix's dist-packages and plans a shipped scene with it.
set(prefix ${BINARY_DIR}/install_python_test/prefix)
file(REMOVE_RECURSE ${BINARY_DIR}/install_python_test)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix}
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
set(site ${prefix}/${PYTHON_DIR})
if(NOT EXISTS ${site}/duet/__init__.py)
  message(FATAL_ERROR "no package duet in ${site}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH PYTHONPATH=${site}
  DUET_DATA_DIR=${prefix}/share/duet
  ${PYTHON} -c "import duet, os; assert duet.__file__.startswith('${site}'), duet.__file__; p = duet.plan(os.path.join(duet.data_directory(), 'scenes', 'experiment1.yaml')); print(p.status, p.removals, duet.data_directory())"
  WORKING_DIRECTORY ${BINARY_DIR}/install_python_test
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^solved 4 ")
  message(FATAL_ERROR "the installed package failed: ${rc} ${out} ${err}")
endif()
message(STATUS "installed duet says: ${out}")
