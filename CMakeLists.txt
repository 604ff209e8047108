cmake_minimum_required(VERSION 3.22)
project(duet VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DUET_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DUET_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(DUET_BUILD_PYTHON "Build the Python package duet (pybind11)" ON)

include(GNUInstallDirs)
include(cmake/Sanitizers.cmake)
include(cmake/Dependencies.cmake)
include(cmake/DuetModule.cmake)

# One static library per module; the data flows one way through them (docs/architecture.md).
duet_module(core      DEPS Eigen3::Eigen ${CMAKE_DL_LIBS})
duet_module(robot     DEPS duet_core)
duet_module(scene     DEPS duet_core)
duet_module(collision DEPS duet_robot duet_scene fcl)
duet_module(grasp     DEPS duet_collision)
duet_module(planning  DEPS duet_grasp Threads::Threads ${CMAKE_DL_LIBS})
duet_module(task      DEPS duet_core)
duet_module(execution DEPS duet_collision)
duet_module(placement DEPS duet_task duet_planning)
duet_module(validate  DEPS duet_robot duet_scene fcl nlohmann_json::nlohmann_json)
duet_module(io        DEPS duet_task duet_planning duet_execution duet_placement duet_validate
                           yaml-cpp nlohmann_json::nlohmann_json duet_urdfdom
                           Qhull::qhull_r)
duet_module(view      DEPS duet_io)

# The paper's RRT-Connect lives in a shared module that planning::makeMotionPlanner loads on
# first use (dlopen), so that runs with the default planner never load OMPL (~8 ms a process).
file(GLOB rrtconnect_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/rrtconnect/*.cpp)
add_library(duet_rrtconnect SHARED ${rrtconnect_sources})
target_link_libraries(duet_rrtconnect PRIVATE duet_planning duet_ompl)
target_compile_options(duet_rrtconnect PRIVATE ${DUET_WARNINGS})
set_target_properties(duet_rrtconnect PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib EXPORT_NAME rrtconnect)
# Meshes are read by the shared module libduet_meshfile.so (assimp), loaded on the first mesh.
add_library(duet_meshfile SHARED ${PROJECT_SOURCE_DIR}/src/meshfile/mesh_file.cpp)
target_link_libraries(duet_meshfile PRIVATE Eigen3::Eigen assimp::assimp)
target_compile_options(duet_meshfile PRIVATE ${DUET_WARNINGS})
set_target_properties(duet_meshfile PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib EXPORT_NAME meshfile)
target_compile_definitions(duet_core PRIVATE
  DUET_BUILD_LIB_DIR="${PROJECT_BINARY_DIR}/lib"
  DUET_INSTALL_LIB_DIR="${CMAKE_INSTALL_FULL_LIBDIR}"
  DUET_LIB_DIR_NAME="${CMAKE_INSTALL_LIBDIR}")
add_library(duet INTERFACE)
target_link_libraries(duet INTERFACE ${DUET_MODULES})
add_dependencies(duet duet_rrtconnect duet_meshfile)  # whatever links duet has both modules
add_library(duet::duet ALIAS duet)

add_subdirectory(apps/duet)
if(DUET_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, not a pyenv one on PATH
  endif()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 REQUIRED CONFIG)
  add_subdirectory(python)
endif()

if(DUET_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(DUET_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)
