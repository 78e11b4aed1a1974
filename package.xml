<?xml version="1.0"?>
<package format="3">
  <name>pds</name>
  <version>0.1.0</version>
  <description>Parafoil Dynamics Simulator: staged deployment of a large parafoil carrying a vehicle
    (X-38 V-132), and its confrontation with recorded test drops.</description>
  <maintainer email="pds@example.com">pds team</maintainer>
  <license>BSD-3-Clause</license>

  <!-- Keys are rosdep keys (rosdistro rosdep/base.yaml, python.yaml); scripts/debian_packages.txt
       lists the same as Debian 12 packages for scripts/install_deps.sh. SUNDIALS (CVODES) has no
       rosdep key: it is only in debian_packages.txt (libsundials-dev). -->
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>roslz4</depend>
  <depend>bzip2</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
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
  <depend>yaml-cpp</depend>
  <!-- header-only, used by the exported headers too -->
  <depend>nlohmann-json-dev</depend>
  <build_depend>cli11</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <!-- rostopic / rosbag on every topic need the Python message modules of the message packages
       above (Debian: python3-geometry-msgs, python3-nav-msgs, python3-sensor-msgs, ...) -->
  <exec_depend>rostopic</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <!-- the plot scripts (lib/pds/plot_*.py) -->
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>rviz</exec_depend>
  <test_depend>rostest</test_depend>
  <build_depend>gtest</build_depend>  <!-- pds_flight_checker -->
  <test_depend>gtest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>python3-yaml</test_depend>
  <!-- the rviz config test: Xvfb, ImageMagick's import (and rviz's Python bindings) -->
  <test_depend>xvfb</test_depend>
  <test_depend>imagemagick</test_depend>
</package>
