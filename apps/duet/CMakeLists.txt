file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(duet_cli ${app_sources})
set_target_properties(duet_cli PROPERTIES OUTPUT_NAME duet RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(duet_cli PRIVATE duet CLI11::CLI11)
target_compile_options(duet_cli PRIVATE ${DUET_WARNINGS})
target_compile_definitions(duet_cli PRIVATE DUET_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  DUET_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/duet")
install(TARGETS duet_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
