# The ROS node suite: a `pds_ros` library from every src/*/*_ros.cpp (node classes and the one
# message converter; the core libraries never see these files) and thin executables from the
# *_node.cpp files, put where rosrun and roslaunch look for them.
file(GLOB pds_ros_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/*_ros.cpp)
add_library(pds_ros STATIC ${pds_ros_srcs})
target_include_directories(pds_ros PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(pds_ros SYSTEM PUBLIC ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION}
  ${catkin_INCLUDE_DIRS})
target_link_libraries(pds_ros PUBLIC pds_analysis pds_dynamics pds_replay CLI11::CLI11 BZip2::BZip2 ${catkin_LIBRARIES})
add_dependencies(pds_ros ${PROJECT_NAME}_generate_messages_cpp)

# executable name -> its main
set(pds_node_mains
  pds_dynamics:src/pds_dynamics/pds_dynamics_node.cpp
  pds_staging:src/pds_staging/pds_staging_node.cpp
  pds_aero:src/pds_aero/pds_aero_node.cpp
  pds_replay:src/pds_replay/pds_replay_node.cpp
  pds_record_to_bag:src/pds_replay/pds_record_to_bag_node.cpp
  pds_bag_to_record:src/pds_replay/pds_bag_to_record_node.cpp
  pds_bag_recorder:src/pds_replay/pds_bag_recorder_node.cpp)
foreach(entry ${pds_node_mains})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 exe)
  list(GET parts 1 main)
  # Target names end in _node: pds_dynamics etc. are the core libraries' targets.
  add_executable(${exe}_node ${main})
  target_link_libraries(${exe}_node PRIVATE pds_ros)
  set_target_properties(${exe}_node PROPERTIES OUTPUT_NAME ${exe}
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

# The flight checker users add to their own launch files (a rostest test node: gtest inside a ROS
# node, test/rostest/flight_checker.cpp), built with the nodes and installed, unlike the checkers
# of pds's own rostests (cmake/pds_rostests.cmake).
find_package(GTest QUIET)
if(TARGET GTest::gtest)
  add_executable(pds_flight_checker test/rostest/flight_checker.cpp test/rostest/checker_main.cpp)
  target_link_libraries(pds_flight_checker PRIVATE pds_ros GTest::gtest)
  set_target_properties(pds_flight_checker PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
else()
  message(WARNING "pds_flight_checker is not built: no GoogleTest found (install libgtest-dev)")
endif()
