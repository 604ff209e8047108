# One Google Benchmark program per bench/*_bench.cpp; run them from a Release build.
file(GLOB bench_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*_bench.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE duet benchmark::benchmark_main)
  target_compile_options(${name} PRIVATE ${DUET_WARNINGS})
  target_compile_definitions(${name} PRIVATE DUET_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
