<!-- Robot i of field.launch: its coverage node (the online quad node of `algorithm`, or quadOffline), on the
     machine quad_machines[i] when given (quads on board, docs/field.md), then, while i > 0, itself for i - 1. -->
<launch>
  <arg name="i"/>
  <arg name="coverage"/>
  <arg name="map"/>
  <arg name="robots"/>
  <arg name="algorithm"/>
  <arg name="min_visits"/>
  <arg name="starts"/>
  <arg name="seed"/>
  <arg name="z"/>
  <arg name="z_step"/>
  <arg name="quad_machines"/>
  <arg name="output"/>
  <arg name="height" value="$(eval float(arg('z')) + int(arg('i')) * float(arg('z_step')))"/>
  <arg name="machine" value="$(eval (str(arg('quad_machines')).split(',') + [''] * 1000)[int(arg('i'))].strip()
    if str(arg('quad_machines')) else '')"/>

  <node if="$(eval arg('coverage') == 'online')" pkg="swarm_coverage" machine="$(arg machine)"
        type="$(eval {'nc': 'quadNodeCount', 'lrta': 'quadLRTA', 'ec': 'quadEdgeCount', 'pg': 'quadPatrolGRAPH'}[arg('algorithm')])"
        name="quad_$(arg i)_coverage" output="$(arg output)">
    <param name="robot_id" value="$(arg i)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="map" value="$(arg map)"/>
    <param name="z" value="$(arg height)"/>
    <param name="starts" type="str" value="$(arg starts)"/>
    <param name="min_visits" value="$(arg min_visits)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <node if="$(eval arg('coverage') == 'offline')" pkg="swarm_coverage" type="quadOffline" machine="$(arg machine)"
        name="quad_$(arg i)_offline" output="$(arg output)">
    <param name="robot_id" value="$(arg i)"/>
    <param name="map" value="$(arg map)"/>
    <param name="z" value="$(arg height)"/>
  </node>

  <include if="$(eval int(arg('i')) > 0)" file="$(dirname)/field_robot.launch">
    <arg name="i" value="$(eval int(arg('i')) - 1)"/>
    <arg name="coverage" value="$(arg coverage)"/>
    <arg name="map" value="$(arg map)"/>
    <arg name="robots" value="$(arg robots)"/>
    <arg name="algorithm" value="$(arg algorithm)"/>
    <arg name="min_visits" value="$(arg min_visits)"/>
    <arg name="starts" value="$(arg starts)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="z" value="$(arg z)"/>
    <arg name="z_step" value="$(arg z_step)"/>
    <arg name="quad_machines" value="$(arg quad_machines)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
