# End-to-end tests of the built duet binary (shell scripts: exit codes, outputs, validation).
add_test(NAME cli.commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
  $<TARGET_FILE:duet_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.commands PROPERTIES TIMEOUT 600)
