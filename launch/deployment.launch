<launch>
  <!-- A simulated X-38 V-132 deployment: pds_aero, pds_staging and pds_dynamics in /pds, a recorded
       drop replayed beside it in /flight (flight:=), a bag of every pds topic and tf (record:=true)
       and rviz (rviz:=true). Sim time (/clock, use_sim_time) runs as fast as the computation
       allows. The launch ends by itself when the drop ends.
       Example: roslaunch pds deployment.launch flight:=$(rospack find pds)/../shared/data/p3d5_like record:=true -->
  <arg name="scenario" default="$(find pds)/config/p3d5_like.yaml" doc="scenario YAML"/>
  <arg name="flight" default="" doc="drop record (NAME.csv, NAME.yaml or stem) or .bag to replay alongside"/>
  <arg name="record" default="false" doc="write a bag of every /pds and /flight topic, /tf and /tf_static"/>
  <arg name="bag" default="pds_deployment.bag" doc="bag path (relative paths land in ROS_HOME)"/>
  <arg name="rviz" default="false" doc="show the two bodies, lines, frames and canopy in rviz"/>
  <arg name="realtime_factor" default="0" doc="0: as fast as possible; N: N x real time"/>

  <param name="/use_sim_time" value="true"/>

  <include file="$(find pds)/launch/pds_nodes.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="realtime_factor" value="$(arg realtime_factor)"/>
  </include>

  <group if="$(eval flight != '')">
    <group ns="flight">
      <node pkg="pds" type="pds_replay" name="replay" output="screen">
        <param if="$(eval flight.endswith('.bag'))" name="bag" value="$(arg flight)"/>
        <param unless="$(eval flight.endswith('.bag'))" name="record" value="$(arg flight)"/>
      </node>
    </group>
    <!-- The simulation starts once the replay is ready, so both appear on one time axis. -->
    <rosparam param="/pds/dynamics/wait_for_topics">[/flight/run_status]</rosparam>
  </group>

  <group if="$(arg record)">
    <!-- Every publisher waits for the recorder, so the bag holds every sample. -->
    <rosparam param="/pds/dynamics/wait_for_subscribers">
      [state, parafoil/odom, vehicle/odom, markers, /tf, /tf_static, record_meta, run_status]</rosparam>
    <rosparam param="/pds/staging/wait_for_subscribers">[staging/status:2, staging/events]</rosparam>
    <rosparam if="$(eval flight != '')" param="/flight/replay/wait_for_subscribers">
      [state, derived, vehicle/odom, /tf, record_meta, run_status]</rosparam>
    <node pkg="rosbag" type="record" name="recorder" output="screen"
          args="--buffsize=0 --tcpnodelay -O $(arg bag) -e '/pds/.*|/flight/.*|/tf|/tf_static' -x /pds/staging/request"/>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find pds)/config/rviz/pds.rviz"/>
</launch>
