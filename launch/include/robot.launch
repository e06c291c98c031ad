<!-- Robot i of online.launch (its quad node and vehicle stand-in), then, while i > 0, itself for i - 1.
     Nodes stay in the root namespace and name their topics quad_<i>/... themselves (interfaces.md). -->
<launch>
  <arg name="i"/>
  <arg name="executable"/>
  <arg name="map"/>
  <arg name="robots"/>
  <arg name="min_visits"/>
  <arg name="starts"/>
  <arg name="sim"/>
  <arg name="seed"/>
  <arg name="z"/>
  <arg name="z_step"/>
  <arg name="control_mode"/>
  <arg name="speed"/>
  <arg name="allow_unreachable"/>
  <arg name="output"/>
  <arg name="start_held" default="false"/>
  <arg name="drop_probability" default="0"/>

  <node pkg="swarm_coverage" type="$(arg executable)" name="quad_$(arg i)_coverage" output="$(arg output)">
    <param name="robot_id" value="$(arg i)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="map" value="$(arg map)"/>
    <param name="z" value="$(eval float(arg('z')) + int(arg('i')) * float(arg('z_step')))"/>
    <param name="control_mode" value="$(arg control_mode)"/>
    <param name="starts" type="str" value="$(arg starts)"/>
    <param name="min_visits" value="$(arg min_visits)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="allow_unreachable" value="$(arg allow_unreachable)"/>
    <param name="start_held" value="$(arg start_held)"/>
    <param name="drop_probability" type="double" value="$(arg drop_probability)"/>
  </node>

  <node if="$(eval arg('sim') == 'kinematic')" pkg="swarm_coverage" type="kinematic_vehicle"
        name="quad_$(arg i)_vehicle" output="$(arg output)">
    <param name="robot_id" value="$(arg i)"/>
    <param name="map" value="$(arg map)"/>
    <param name="starts" type="str" value="$(arg starts)"/>
    <param name="speed" value="$(arg speed)"/>
  </node>

  <include if="$(eval int(arg('i')) > 0)" file="$(dirname)/robot.launch">
    <arg name="i" value="$(eval int(arg('i')) - 1)"/>
    <arg name="executable" value="$(arg executable)"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="robots" value="$(arg robots)"/>
    <arg name="min_visits" value="$(arg min_visits)"/>
    <arg name="starts" value="$(arg starts)"/>
    <arg name="sim" value="$(arg sim)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="z" value="$(arg z)"/>
    <arg name="z_step" value="$(arg z_step)"/>
    <arg name="control_mode" value="$(arg control_mode)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="allow_unreachable" value="$(arg allow_unreachable)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="start_held" value="$(arg start_held)"/>
    <arg name="drop_probability" value="$(arg drop_probability)"/>
  </include>
</launch>
