# rostest suites: a real master and the real nodes. One checker executable per kind of check
# (test/rostest/*_checker.cpp, gtest inside a ROS node), reused by every .test file of that kind;
# every test/rostest/*.test is one rostest. Plus the batch-equals-ROS check, a script around
# roslaunch (the launch with record:=true, pds_sim and pds_bag_to_record).
set(pds_rostest_env "ROS_HOME=${CMAKE_BINARY_DIR}/ros_home;ROS_HOSTNAME=localhost")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/ros_home)

foreach(kind trim tf staging replay aero)
  catkin_add_executable_with_gtest(pds_${kind}_checker test/rostest/${kind}_checker.cpp
    test/rostest/checker_main.cpp EXCLUDE_FROM_ALL)
  target_link_libraries(pds_${kind}_checker pds_ros)
  add_dependencies(tests pds_${kind}_checker)
endforeach()

file(GLOB pds_rostest_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/rostest/*.test)
foreach(file ${pds_rostest_files})
  add_rostest(${file})
  # The CTest name catkin gives it (see rostest-extras.cmake).
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${file})
  string(REPLACE "/" "_" rel ${rel})
  set_tests_properties(_ctest_${PROJECT_NAME}_rostest_${rel} PROPERTIES ENVIRONMENT "${pds_rostest_env}")
endforeach()

add_test(NAME rostest_batch_equals_ros
  COMMAND ${PROJECT_SOURCE_DIR}/test/rostest/batch_equals_ros.sh ${CATKIN_DEVEL_PREFIX}
    ${PROJECT_SOURCE_DIR}/test/rostest/scenarios/short_effects.yaml ${CMAKE_BINARY_DIR}/batch_equals_ros)
set_tests_properties(rostest_batch_equals_ros PROPERTIES ENVIRONMENT "${pds_rostest_env}" TIMEOUT 180)

# The flight checker can fail, and its cost is pds_compare's: flight_cost.test run with bounds it
# must fail, and pds_compare on the run the checker heard.
add_test(NAME rostest_flight_cost_fails
  COMMAND ${PROJECT_SOURCE_DIR}/test/rostest/flight_cost_fails.sh ${CATKIN_DEVEL_PREFIX}
    ${PROJECT_SOURCE_DIR}/test/data/shared_records/p3d5_like ${CMAKE_BINARY_DIR}/flight_cost_fails)
set_tests_properties(rostest_flight_cost_fails PROPERTIES ENVIRONMENT "${pds_rostest_env}" TIMEOUT 180)

# The converter and bag I/O (no master needed).
catkin_add_gtest(test_ros_conversions test/ros/test_conversions.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
target_link_libraries(test_ros_conversions pds_ros ${GTEST_MAIN_LIBRARIES})
target_compile_definitions(test_ros_conversions PRIVATE PDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PDS_SHARED_RECORDS_DIR="${PROJECT_SOURCE_DIR}/test/data/shared_records")

# .bag flights in pds_compare, pds_fit and pds_diagnose (no master needed): the tools run as processes
# on bags pds_record_to_bag writes.
catkin_add_gtest(test_bag_flights test/ros/test_bag_flights.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
target_link_libraries(test_bag_flights pds_ros ${GTEST_MAIN_LIBRARIES})
target_compile_definitions(test_bag_flights PRIVATE PDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PDS_SHARED_RECORDS_DIR="${PROJECT_SOURCE_DIR}/test/data/shared_records")
add_dependencies(test_bag_flights pds_compare pds_fit pds_diagnose pds_record_to_bag_node)

# How a launch ends: a clean end is not reported as a death, the bag starts with the drop, and a
# flight that cannot be read fails the run checker (test/launch_end/).
add_test(NAME rostest_launch_end
  COMMAND ${PROJECT_SOURCE_DIR}/test/launch_end/launch_end.sh ${CATKIN_DEVEL_PREFIX}
    ${PROJECT_SOURCE_DIR}/test/rostest/scenarios/short_p3d5.yaml ${PROJECT_SOURCE_DIR}/test/data/shared_records/p3d5_like
    ${CMAKE_BINARY_DIR}/launch_end)
set_tests_properties(rostest_launch_end PROPERTIES ENVIRONMENT "${pds_rostest_env}" TIMEOUT 300)

# The shipped rviz config on a live deployment under Xvfb (issue 17): every row of rviz's Displays
# panel Ok, no rviz warning or error, the canopy and the vehicle in a screenshot, a clean end
# (test/rviz/test_rviz_config.py; Debian packages xvfb, imagemagick, python3-rviz).
add_test(NAME rviz_config
  COMMAND ${PROJECT_SOURCE_DIR}/test/rviz/rviz_config.sh ${CATKIN_DEVEL_PREFIX} ${PROJECT_SOURCE_DIR}
    ${CMAKE_BINARY_DIR}/rviz_config)
set_tests_properties(rviz_config PROPERTIES ENVIRONMENT "${pds_rostest_env}" TIMEOUT 400)

# The PlotJuggler layout's curves are number fields of the messages as built (config/plotjuggler_pds.xml;
# on live topics: test/rostest/plot_fields.test).
add_test(NAME plotjuggler_layout
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/plotjuggler/test_layout_fields.py
    --layout ${PROJECT_SOURCE_DIR}/config/plotjuggler_pds.xml
    --msg-python ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_PYTHON_DESTINATION})

# The field echoes' parsing (test/rostest/topic_echo_checker.py): the number after rostopic's warnings.
add_test(NAME topic_echo_parsing
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/rostest/test_topic_echo_checker.py)
