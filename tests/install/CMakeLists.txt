string(REPLACE ";" " " sanitize_link_flags "${DUET_SANITIZE_FLAGS}")
# Installs the tree into a scratch prefix and builds a find_package(duet) consumer against it.
add_test(NAME install.find_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
    -DCXX=${CMAKE_CXX_COMPILER} "-DLINK_FLAGS=${sanitize_link_flags}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600)
