<launch>
  <!-- The simulation nodes in namespace /pds: the aero database, the staging sequencer and the
       dynamics (which drives /clock and, when the drop ends, exits or
       with end_launch:=true ends the launch). Included by deployment.launch
       and by the rostests; start gates (wait_for_subscribers, wait_for_topics) are set by the
       includer as /pds/<node>/... parameters. -->
  <arg name="scenario" doc="scenario YAML (format pds-scenario/1)"/>
  <arg name="required" default="true" doc="the launch ends when a node exits (false in rostests)"/>
  <arg name="realtime_factor" default="0" doc="0: as fast as the computation allows; N: N x real time"/>
  <arg name="overlay" default="" doc="scenario overlay YAML applied on top (e.g. pds_diagnose's overlay.yaml)"/>
  <arg name="end_launch" default="false" doc="true: a drop that ends well ends the launch (as Ctrl-C would), not a death of a required node"/>

  <group ns="pds">
    <param name="scenario" value="$(arg scenario)"/>
    <rosparam if="$(eval overlay != '')" param="overlays" subst_value="true">['$(arg overlay)']</rosparam>
    <node pkg="pds" type="pds_aero" name="aero" output="screen" required="$(arg required)"/>
    <node pkg="pds" type="pds_staging" name="staging" output="screen" required="$(arg required)"/>
    <node pkg="pds" type="pds_dynamics" name="dynamics" output="screen" required="$(arg required)">
      <param name="realtime_factor" value="$(arg realtime_factor)"/>
      <param name="end_launch" value="$(arg end_launch)"/>
    </node>
  </group>
</launch>
