<launch>
  <!-- A simulated X-38 V-132 deployment: pds_aero, pds_staging and pds_dynamics in /pds, a recorded
       drop replayed beside it in /flight (flight:=), a bag of every pds topic and tf (record:=true)
       and rviz (rviz:=true). Sim time (/clock, use_sim_time) runs as fast as the computation
       allows, from the scenario's start (the deployment, in time since vehicle release), so a bag
       starts with the drop. The launch ends by itself when the drop ends (and, with record:=true,
       once the bag holds every message of it): the dynamics node then ends roslaunch as Ctrl-C
       would, roslaunch exits 0 and reports no death. Every node is required: when one dies or
       fails (a flight that cannot be read), roslaunch ends the whole scenario with a red
       "REQUIRED process [...] has died!" after the node's error naming the cause, and the
       recorder closes what it holds as BAG.partial (readable). roslaunch itself exits 0 either
       way: test/rostest/run_checker.py is the check that fails on a failed run.
       Example: roslaunch pds deployment.launch flight:=$(rospack find pds)/test/data/shared_records/p3d5_like record:=true -->
  <arg name="scenario" default="$(find pds)/config/p3d5_like.yaml" doc="scenario YAML"/>
  <arg name="flight" default="" doc="drop record (NAME.csv, NAME.yaml or stem) or .bag to replay alongside"/>
  <arg name="record" default="false" doc="write a bag of every /pds and /flight topic, /tf and /tf_static"/>
  <arg name="bag" default="pds_deployment.bag" doc="bag path (relative paths land in ROS_HOME)"/>
  <arg name="rviz" default="false" doc="show the two bodies, lines, frames and canopy in rviz"/>
  <arg name="realtime_factor" default="0" doc="0: as fast as possible; N: N x real time"/>
  <arg name="overlay" default="" doc="scenario overlay YAML (e.g. the diagnosis' overlay.yaml: adds the found effect)"/>
  <arg name="required" default="true" doc="false: a node that dies does not end the launch (the node_fault watchdog test)"/>

  <param name="/use_sim_time" value="true"/>

  <include file="$(find pds)/launch/pds_nodes.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="realtime_factor" value="$(arg realtime_factor)"/>
    <arg name="overlay" value="$(arg overlay)"/>
    <arg name="required" value="$(arg required)"/>
    <arg name="end_launch" value="true"/>
  </include>

  <group if="$(eval flight != '')">
    <group ns="flight">
      <!-- required: a record that cannot be read ends the launch with its message -->
      <node pkg="pds" type="pds_replay" name="replay" output="screen" required="$(arg required)">
        <param if="$(eval flight.endswith('.bag'))" name="bag" value="$(arg flight)"/>
        <param unless="$(eval flight.endswith('.bag'))" name="record" value="$(arg flight)"/>
        <!-- Follows /clock; ends with the simulation and stays up until the launch ends. -->
        <param name="end_with" value="/pds/run_status"/>
        <param name="exit_at_end" value="false"/>
        <rosparam if="$(arg record)" param="wait_for_subscribers">
          [state, derived, vehicle/odom, /tf, record_meta, run_status]</rosparam>
      </node>
    </group>
    <!-- The simulation starts once the replay is ready, so both appear on one time axis. -->
    <rosparam param="/pds/dynamics/wait_for_topics">[/flight/run_status]</rosparam>
  </group>

  <group if="$(arg record)">
    <!-- Every publisher waits for the recorder, and the dynamics ends only once the recorder holds
         every message the run published (counted in the final run_status messages). -->
    <rosparam param="/pds/dynamics/wait_for_subscribers">
      [state, parafoil/odom, vehicle/odom, vehicle/imu, markers, /tf, /tf_static, record_meta, run_status]</rosparam>
    <rosparam param="/pds/dynamics/end_after_topics">[/recorder/status]</rosparam>
    <rosparam param="/pds/staging/wait_for_subscribers">[staging/status:2, staging/events]</rosparam>
    <node pkg="pds" type="pds_bag_recorder" name="recorder" output="screen" required="$(arg required)">
      <param name="bag" value="$(arg bag)"/>
      <rosparam unless="$(eval flight != '')" param="complete_when">[/pds/run_status]</rosparam>
      <rosparam if="$(eval flight != '')" param="complete_when">[/pds/run_status, /flight/run_status]</rosparam>
    </node>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find pds)/config/rviz/pds.rviz"/>
</launch>
