<launch>
  <!-- A recorded drop alone: pds_replay drives /clock and publishes in /flight; optional bag.
       Example: roslaunch pds replay.launch flight:=$(rospack find pds)/test/data/shared_records/p3d3_like -->
  <arg name="flight" doc="drop record (NAME.csv, NAME.yaml or stem) or .bag"/>
  <arg name="realtime_factor" default="0" doc="0: as fast as possible; N: N x real time"/>
  <arg name="record" default="false"/>
  <arg name="bag" default="pds_replay.bag"/>

  <param name="/use_sim_time" value="true"/>
  <group ns="flight">
    <node pkg="pds" type="pds_replay" name="replay" output="screen" required="true">
      <param if="$(eval flight.endswith('.bag'))" name="bag" value="$(arg flight)"/>
      <param unless="$(eval flight.endswith('.bag'))" name="record" value="$(arg flight)"/>
      <param name="drive_clock" value="true"/>
      <param name="realtime_factor" value="$(arg realtime_factor)"/>
      <!-- the end of the record ends the launch (no "REQUIRED process has died") -->
      <param name="end_launch" value="true"/>
      <rosparam if="$(arg record)" param="wait_for_subscribers">[state, derived, vehicle/odom, /tf, record_meta, run_status]</rosparam>
      <rosparam if="$(arg record)" param="end_after_topics">[/recorder/status]</rosparam>
    </node>
  </group>
  <node if="$(arg record)" pkg="pds" type="pds_bag_recorder" name="recorder" output="screen" required="true">
    <param name="bag" value="$(arg bag)"/>
    <param name="regex" value="/flight/.*|/tf"/>
    <rosparam param="complete_when">[/flight/run_status]</rosparam>
  </node>
</launch>
