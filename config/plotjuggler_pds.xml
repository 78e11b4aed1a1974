<?xml version='1.0' encoding='UTF-8'?>
<!-- PlotJuggler layout for a pds deployment (live with the ROS Topic Subscriber, or a bag recorded
     with record:=true): the simulation (/pds, blue) against the replayed drop (/flight, red), as
     the flight engineer compares them. Curves are topic field paths, the names rostopic echo and
     rqt_plot take; NED z is down, so the altitude plots are flipped. Angles in rad, SI units.
     Every curve path is checked against the messages (test/plotjuggler/test_layout_fields.py) and
     echoed on a live deployment (test/rostest/plot_fields.test).
     Load: rosrun plotjuggler plotjuggler -l $(rospack find pds)/config/plotjuggler_pds.xml -->
<root>
 <tabbed_widget name="Main Window" parent="main_window">
  <Tab tab_name="Drop" containers="1">
   <Container>
    <DockSplitter orientation="-" count="3" sizes="0.333333;0.333333;0.333333">
     <DockSplitter orientation="|" count="2" sizes="0.5;0.5">
      <DockArea name="vehicle altitude: NED z [m], flipped">
       <plot mode="TimeSeries" style="Lines" flip_x="false" flip_y="true">
        <range left="0.000000" right="1.000000" bottom="0.000000" top="1.000000"/>
        <limitY/>
        <curve name="/pds/state/vehicle_pos_ned_m/z" color="#1f77b4"/>
        <curve name="/flight/state/vehicle_pos_ned_m/z" color="#d62728"/>
       </plot>
      </DockArea>
      <DockArea name="vehicle descent rate: NED vz [m/s]">
       <plot mode="TimeSeries" style="Lines" flip_x="false" flip_y="false">
        <range left="0.000000" right="1.000000" bottom="0.000000" top="1.000000"/>
        <limitY/>
        <curve name="/pds/state/vehicle_vel_ned_mps/z" color="#1f77b4"/>
        <curve name="/flight/state/vehicle_vel_ned_mps/z" color="#d62728"/>
       </plot>
      </DockArea>
     </DockSplitter>
     <DockSplitter orientation="|" count="2" sizes="0.5;0.5">
      <DockArea name="speed: canopy airspeed / flight V_r [m/s]">
       <plot mode="TimeSeries" style="Lines" flip_x="false" flip_y="false">
        <range left="0.000000" right="1.000000" bottom="0.000000" top="1.000000"/>
        <limitY/>
        <curve name="/pds/state/airspeed_mps" color="#1f77b4"/>
        <curve name="/flight/derived/V_r_mps" color="#d62728"/>
       </plot>
      </DockArea>
      <DockArea name="angle of attack: parafoil, vehicle [rad]">
       <plot mode="TimeSeries" style="Lines" flip_x="false" flip_y="false">
        <range left="0.000000" right="1.000000" bottom="0.000000" top="1.000000"/>
        <limitY/>
        <curve name="/pds/state/alpha_rad" color="#1f77b4"/>
        <curve name="/flight/derived/parafoil_alpha_rad" color="#d62728"/>
        <curve name="/pds/state/vehicle_alpha_rad" color="#17becf"/>
        <curve name="/flight/derived/vehicle_alpha_rad" color="#ff7f0e"/>
       </plot>
      </DockArea>
     </DockSplitter>
     <DockSplitter orientation="|" count="2" sizes="0.5;0.5">
      <DockArea name="pitch: vehicle [rad]">
       <plot mode="TimeSeries" style="Lines" flip_x="false" flip_y="false">
        <range left="0.000000" right="1.000000" bottom="0.000000" top="1.000000"/>
        <limitY/>
        <curve name="/pds/state/vehicle_euler_rad/y" color="#1f77b4"/>
        <curve name="/flight/state/vehicle_euler_rad/y" color="#d62728"/>
       </plot>
      </DockArea>
      <DockArea name="pitch: parafoil / flight true parafoil pitch [rad]">
       <plot mode="TimeSeries" style="Lines" flip_x="false" flip_y="false">
        <range left="0.000000" right="1.000000" bottom="0.000000" top="1.000000"/>
        <limitY/>
        <curve name="/pds/state/parafoil_euler_rad/y" color="#1f77b4"/>
        <curve name="/flight/derived/true_parafoil_pitch_rad" color="#d62728"/>
       </plot>
      </DockArea>
     </DockSplitter>
    </DockSplitter>
   </Container>
  </Tab>
  <Tab tab_name="Staging" containers="1">
   <Container>
    <DockSplitter orientation="-" count="3" sizes="0.333333;0.333333;0.333333">
     <DockArea name="canopy area S' [m2]">
      <plot mode="TimeSeries" style="Lines" flip_x="false" flip_y="false">
       <range left="0.000000" right="1.000000" bottom="0.000000" top="1.000000"/>
       <limitY/>
       <curve name="/pds/state/area_m2" color="#1f77b4"/>
       <curve name="/pds/staging/status/area_m2" color="#2ca02c"/>
       <curve name="/flight/derived/area_m2" color="#d62728"/>
      </plot>
     </DockArea>
     <DockArea name="stage in progress (0-based, -1 before stage 1)">
      <plot mode="TimeSeries" style="Lines" flip_x="false" flip_y="false">
       <range left="0.000000" right="1.000000" bottom="0.000000" top="1.000000"/>
       <limitY/>
       <curve name="/pds/state/stage" color="#1f77b4"/>
       <curve name="/pds/staging/status/current_stage" color="#2ca02c"/>
       <curve name="/flight/derived/stage" color="#d62728"/>
      </plot>
     </DockArea>
     <DockArea name="dynamic pressure [Pa]">
      <plot mode="TimeSeries" style="Lines" flip_x="false" flip_y="false">
       <range left="0.000000" right="1.000000" bottom="0.000000" top="1.000000"/>
       <limitY/>
       <curve name="/pds/state/q_pa" color="#1f77b4"/>
       <curve name="/flight/derived/q_pa" color="#d62728"/>
      </plot>
     </DockArea>
    </DockSplitter>
   </Container>
  </Tab>
  <currentTabIndex index="0"/>
 </tabbed_widget>
 <use_relative_time_offset enabled="1"/>
 <Plugins>
  <plugin ID="ROS Topic Subscriber">
   <use_header_stamp value="true"/>
   <discard_large_arrays value="true"/>
   <max_array_size value="100"/>
   <boolean_strings_to_number value="true"/>
   <remove_suffix_from_strings value="true"/>
   <selected_topics value="/pds/state;/pds/staging/status;/flight/state;/flight/derived"/>
  </plugin>
 </Plugins>
 <previouslyLoaded_Datafiles/>
 <previouslyLoaded_Streamer name="ROS Topic Subscriber"/>
 <customMathEquations/>
 <snippets/>
</root>
