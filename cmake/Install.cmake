include(CMakePackageConfigHelpers)
set(duet_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/duet)
install(TARGETS duet ${DUET_MODULES} duet_ompl duet_urdfdom EXPORT duetTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS duet_rrtconnect duet_meshfile LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})  # loaded at run time
install(DIRECTORY include/duet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/duet)
install(EXPORT duetTargets NAMESPACE duet:: DESTINATION ${duet_cmake_dir})
configure_package_config_file(cmake/duetConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/duetConfig.cmake INSTALL_DESTINATION ${duet_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/duetConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/duetConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/duetConfigVersion.cmake DESTINATION ${duet_cmake_dir})
