duet_module_tests(core)
duet_module_tests(robot     DEPS duet_io)
duet_module_tests(scene     DEPS duet_io)
duet_module_tests(collision DEPS duet_io)
duet_module_tests(grasp     DEPS duet_io)
duet_module_tests(planning  DEPS duet_io)
duet_module_tests(task      DEPS duet_io)
duet_module_tests(execution DEPS duet_io)
if(DUET_SANITIZE)  # the makespan search's brute force: 100 generated scenes in Release
  target_compile_definitions(duet_execution_tests PRIVATE DUET_MAKESPAN_SCENES=8)
endif()
duet_module_tests(validate  DEPS duet_io)
duet_module_tests(io)
duet_module_tests(view      DEPS duet_io)
add_subdirectory(cli)
add_subdirectory(view)
add_subdirectory(install)
add_subdirectory(fuzz)
add_subdirectory(python)
# Every C++ source follows .clang-format.
add_test(NAME style.clang_format COMMAND sh ${PROJECT_SOURCE_DIR}/tests/style/format_check.sh ${PROJECT_SOURCE_DIR})
# The tree speaks of the product only: no machine paths, ticket or round-of-work numbers, files
# or tools outside the repository.
add_test(NAME style.product_text COMMAND sh ${PROJECT_SOURCE_DIR}/tests/style/product_text_check.sh ${PROJECT_SOURCE_DIR})
