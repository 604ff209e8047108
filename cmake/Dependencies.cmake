# Every dependency comes from a Debian package (scripts/install_deps.sh); nothing downloads.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(ompl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)
find_package(assimp 5 REQUIRED)  # mesh files of robot links (the module src/meshfile/)
find_package(Qhull REQUIRED)     # their convex hulls

# OMPL 1.5 exports only variables; wrap them once.
add_library(duet_ompl INTERFACE)
target_include_directories(duet_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(duet_ompl INTERFACE ${OMPL_LIBRARIES})

add_library(duet_urdfdom INTERFACE)
target_include_directories(duet_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
# urdfdom's headers are TinyXML's (liburdfdom-dev depends on libtinyxml-dev); Duet reads the
# joints' tree with it before urdfdom builds one (src/io/cell_parts.cpp).
target_link_libraries(duet_urdfdom INTERFACE ${urdfdom_LIBRARIES} tinyxml)

if(DUET_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(DUET_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
