# End-to-end tests of the built duet binary (shell scripts: exit codes, outputs, validation).
add_test(NAME cli.commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
  $<TARGET_FILE:duet_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.commands PROPERTIES TIMEOUT 600)
# duet robot (description, --fk by hand, --reach) and duet validate -v.
add_test(NAME cli.robot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/robot_test.sh
  $<TARGET_FILE:duet_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.robot PROPERTIES TIMEOUT 600)
# docs/formats.md's settings table against `duet settings --markdown`; the flags in --help.
add_test(NAME cli.settings_docs COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/settings_docs_test.sh
  $<TARGET_FILE:duet_cli> ${PROJECT_SOURCE_DIR})
# Soak: a few dozen generated scenes (6 to 15 objects), both planners; every solved plan must
# validate (scripts/soak.sh runs 1000).
# Under the sanitizers (50 to 75 times slower) 2 of the 24 scenes: the same code paths in a
# fraction of the time (docs/hardening.md; 6 scenes still took over 900 s under ASan + UBSan).
if(DUET_SANITIZE)
  set(soak_scenes 2)
else()
  set(soak_scenes 24)
endif()
add_test(NAME cli.soak COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/soak.sh ${soak_scenes} "mcr rrtconnect" 101)
set_tests_properties(cli.soak PROPERTIES TIMEOUT 900
  ENVIRONMENT "DUET=$<TARGET_FILE:duet_cli>;SOAK_DIR=${PROJECT_BINARY_DIR}/soak")
add_test(NAME cli.experiments COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/experiments_test.sh $<TARGET_FILE:duet_cli> ${PROJECT_SOURCE_DIR})
# Mutations of a real plan, one per validator rule: each must fail validation.
add_test(NAME cli.mutations COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mutation_test.sh $<TARGET_FILE:duet_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.experiments PROPERTIES TIMEOUT 600)
# The shipped scenes on the official UR5 cell (meshes, parts): plan, validate, resim, mutations.
add_test(NAME cli.official COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/official_test.sh $<TARGET_FILE:duet_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.official PROPERTIES TIMEOUT 900)
# The Baxter cell (7-DOF arms): its scenes with both planners, validate, resim.
add_test(NAME cli.baxter COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/baxter_test.sh $<TARGET_FILE:duet_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.baxter PROPERTIES TIMEOUT 900)
# Under the sanitizers (50 to 75 times slower) the end-to-end scripts plan fewer scenes.
if(DUET_SANITIZE)
  set_tests_properties(cli.experiments cli.official cli.baxter PROPERTIES ENVIRONMENT DUET_E2E_LIGHT=1)
endif()
set_tests_properties(cli.mutations PROPERTIES TIMEOUT 300)
# Relocated plans (--dispose relocate) under duet validate and resim.py, and mutations of one
# per placement rule.
add_test(NAME cli.relocation COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/relocation_test.sh $<TARGET_FILE:duet_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.relocation PROPERTIES TIMEOUT 900)
# A robot whose URDF is a xacro: --xacro-arg, and a bad xacro or argument exits 2 in one line.
add_test(NAME cli.xacro COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/xacro_test.sh
  $<TARGET_FILE:duet_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.xacro PROPERTIES TIMEOUT 300)
# The independent re-simulation's own kernels and whole-plan cases (scripts/resim*.py).
add_test(NAME resim.pytest COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/resim)
set_tests_properties(resim.pytest PROPERTIES TIMEOUT 300)
