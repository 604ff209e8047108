# The player and the render command end to end: errors and outputs of the built binary (shell),
# and the player in headless Chromium (Node.js + playwright-core from package.json, installed by
# scripts/install_deps.sh).
add_test(NAME view.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_cli_test.sh
  $<TARGET_FILE:duet_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli)
find_program(DUET_NODE node REQUIRED)
add_test(NAME view.player COMMAND ${DUET_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/player_test.mjs
  $<TARGET_FILE:duet_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/player)
set_tests_properties(view.cli view.player PROPERTIES TIMEOUT 300)
