<!-- Robot i of offline.launch (its quadOffline node and vehicle stand-in), then, while i > 0, itself for i - 1.
     Nodes stay in the root namespace and name their topics quad_<i>/... themselves (interfaces.md). -->
<launch>
  <arg name="i"/>
  <arg name="map"/>
  <arg name="starts"/>
  <arg name="sim"/>
  <arg name="z"/>
  <arg name="z_step"/>
  <arg name="control_mode"/>
  <arg name="speed"/>
  <arg name="output"/>

  <node pkg="swarm_coverage" type="quadOffline" name="quad_$(arg i)_offline" output="$(arg output)">
    <param name="robot_id" value="$(arg i)"/>
    <param name="map" value="$(arg map)"/>
    <param name="z" value="$(eval float(arg('z')) + int(arg('i')) * float(arg('z_step')))"/>
    <param name="control_mode" value="$(arg control_mode)"/>
  </node>

  <node if="$(eval arg('sim') == 'kinematic')" pkg="swarm_coverage" type="kinematic_vehicle"
        name="quad_$(arg i)_vehicle" output="$(arg output)">
    <param name="robot_id" value="$(arg i)"/>
    <param name="map" value="$(arg map)"/>
    <param name="starts" type="str" value="$(arg starts)"/>
    <param name="speed" value="$(arg speed)"/>
  </node>

  <include if="$(eval int(arg('i')) > 0)" file="$(dirname)/offline_robot.launch">
    <arg name="i" value="$(eval int(arg('i')) - 1)"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="starts" value="$(arg starts)"/>
    <arg name="sim" value="$(arg sim)"/>
    <arg name="z" value="$(arg z)"/>
    <arg name="z_step" value="$(arg z_step)"/>
    <arg name="control_mode" value="$(arg control_mode)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
