# Fuzz targets (docs/hardening.md), one LLVMFuzzerTestOneInput per file <name>_fuzz.cpp.
# With DUET_FUZZ (Clang) each is a libFuzzer binary and ctest runs it for DUET_FUZZ_SECONDS
# from its seed corpus; in every build it replays its seed corpus (corpus/<name>) and each of
# its regression inputs (regressions/<name>/*, one test each: inputs that once failed).
# Labels: fuzz_replay (seed and regression replays, in CI's sanitizer stage), fuzz_run.
set(DUET_FUZZ_TARGETS scene robot problem plan_json abstract_plan)
set(DUET_FUZZ_SECONDS 30 CACHE STRING "Seconds ctest runs each fuzz target (DUET_FUZZ builds)")
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
foreach(name ${DUET_FUZZ_TARGETS})
  set(target fuzz_${name})
  if(DUET_FUZZ)
    add_executable(${target} ${fuzz_dir}/${name}_fuzz.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${target} PROPERTIES DUET_STATIC_SANITIZER_RUNTIME ON)
  else()
    add_executable(${target} ${fuzz_dir}/${name}_fuzz.cpp ${fuzz_dir}/standalone_main.cpp)
  endif()
  target_link_libraries(${target} PRIVATE duet_io duet_validate)
  target_compile_options(${target} PRIVATE ${DUET_WARNINGS})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  set(env "DUET_DATA_DIR=${PROJECT_SOURCE_DIR}/data")

  add_test(NAME fuzz.${name}.corpus COMMAND ${target} -runs=0 ${fuzz_dir}/corpus/${name})
  file(GLOB regressions CONFIGURE_DEPENDS ${fuzz_dir}/regressions/${name}/*)
  set(tests fuzz.${name}.corpus)
  foreach(input ${regressions})
    get_filename_component(input_name ${input} NAME)
    add_test(NAME fuzz.${name}.regression.${input_name} COMMAND ${target} ${input})
    list(APPEND tests fuzz.${name}.regression.${input_name})
  endforeach()
  if(DUET_FUZZ)
    # New inputs go to a scratch corpus in the build tree; the seeds stay as committed.
    add_test(NAME fuzz.${name}.run
      COMMAND ${CMAKE_COMMAND} -E env ${env}
        bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh --binary $<TARGET_FILE:${target}>
        ${name} ${DUET_FUZZ_SECONDS})
    set_tests_properties(fuzz.${name}.run PROPERTIES TIMEOUT 600 LABELS fuzz_run)
  endif()
  set_tests_properties(${tests} PROPERTIES TIMEOUT 300 ENVIRONMENT ${env} LABELS fuzz_replay)
endforeach()
