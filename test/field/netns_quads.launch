<!-- The quads' side of test/field/netns_multi_machine.py: robot 0 and 1's quadOffline nodes, started in the
     second network namespace against the master in the first (ROS_MASTER_URI, ROS_IP set by the test). -->
<launch>
  <arg name="map"/>
  <include file="$(find swarm_coverage)/launch/include/field_robot.launch">
    <arg name="i" value="1"/>
    <arg name="coverage" value="offline"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="robots" value="2"/>
    <arg name="algorithm" value=""/>
    <arg name="min_visits" value="1"/>
    <arg name="starts" value="0,35"/>
    <arg name="seed" value="0"/>
    <arg name="z" value="1.0"/>
    <arg name="z_step" value="0.5"/>
    <arg name="quad_machines" value=""/>
    <arg name="output" value="log"/>
  </include>
</launch>
