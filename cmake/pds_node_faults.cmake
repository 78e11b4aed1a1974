# Node faults: the recording deployment with a flight replayed beside it, each node killed in turn
# mid-drop (test/rostest/node_fault.py). `required`: the launch as shipped (roslaunch ends the
# scenario, the bag is closed, a relaunch runs whole); `watchdog`: no node required, so the nodes
# themselves must notice the loss. Real roslaunch processes, one master per test on a free port.
foreach(mode required watchdog)
  add_test(NAME rostest_node_fault_${mode}
    COMMAND ${PROJECT_SOURCE_DIR}/test/rostest/node_fault.sh ${CATKIN_DEVEL_PREFIX} ${mode}
      ${PROJECT_SOURCE_DIR}/test/rostest/scenarios/short_p3d5.yaml ${PROJECT_SOURCE_DIR}/test/data/shared_records/p3d5_like
      ${CMAKE_BINARY_DIR}/node_fault_${mode})
  set_tests_properties(rostest_node_fault_${mode} PROPERTIES
    ENVIRONMENT "ROS_HOSTNAME=localhost" TIMEOUT 300)
endforeach()

# The helpers' liveness check (a process reaped between the open and the read of its stat file is gone).
add_test(NAME ros_process_support
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/rostest/test_ros_process_support.py)
