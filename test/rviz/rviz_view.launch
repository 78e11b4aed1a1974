<launch>
  <!-- The deployment the rviz config test (test_rviz_config.py) looks at: the short p3d5 scenario with
       the shared p3d5_like drop replayed beside it, at 3 x real time, started only once rviz is up
       (its tf listener has subscribed; no other node of the run listens to /tf), so the drop does
       not end before rviz can draw it. -->
  <arg name="flight"/>
  <include file="$(find pds)/launch/deployment.launch">
    <arg name="scenario" value="$(find pds)/test/rostest/scenarios/short_p3d5.yaml"/>
    <arg name="flight" value="$(arg flight)"/>
    <arg name="realtime_factor" value="3"/>
  </include>
  <rosparam param="/pds/dynamics/wait_for_subscribers">[/tf]</rosparam>
  <!-- rviz starts after roslaunch has told which config it gives rviz: seconds on a loaded machine -->
  <param name="/pds/dynamics/wait_timeout_s" value="120"/>
</launch>
