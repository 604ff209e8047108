# duet_module(<name> DEPS ...): static library duet_<name> from src/<name>/*.cpp.
# A module with no sources yet is an INTERFACE library, so the tree builds while it grows.
set(DUET_MODULES "")
set(DUET_WARNINGS -Wall -Wextra -Wpedantic)
function(duet_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  set(target duet_${name})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} PUBLIC ${M_DEPS})
    target_compile_options(${target} PRIVATE ${DUET_WARNINGS})
    target_compile_definitions(${target} PRIVATE
      DUET_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
      DUET_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/duet")
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} INTERFACE ${M_DEPS})
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  set(DUET_MODULES ${DUET_MODULES} ${target} PARENT_SCOPE)
endfunction()

# duet_module_tests(<name> DEPS ...): one executable per module from tests/<name>/*_test.cpp.
function(duet_module_tests name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${name}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  set(target duet_${name}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE duet_${name} ${M_DEPS} GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(${target} PRIVATE ${DUET_WARNINGS})
  target_compile_definitions(${target} PRIVATE
    DUET_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    DUET_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${DUET_TEST_TIMEOUT})
endfunction()
