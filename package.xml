<?xml version="1.0"?>
<package format="3">
  <name>pds</name>
  <version>0.1.0</version>
  <description>Parafoil Dynamics Simulator: staged deployment of a large parafoil carrying a vehicle
    (X-38 V-132), and its confrontation with recorded test drops.</description>
  <maintainer email="pds@example.com">pds team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_msgs</depend>
  <depend>topic_tools</depend>
  <depend>tf2_ros</depend>
  <depend>eigen</depend>
  <depend>sundials</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rostopic</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>python3-yaml</test_depend>
</package>
