<!-- Robot i of field_emulated.launch: its emulated PX4 vehicle (field_emulator) and (unless quads is false) its
     coverage node (the online quad node of `algorithm`, or quadOffline), then, while i > 0, itself for i - 1. -->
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
  <arg name="udp_base_port"/>
  <arg name="loss"/>
  <arg name="duplicate"/>
  <arg name="reorder"/>
  <arg name="delay"/>
  <arg name="cut_robot"/>
  <arg name="cut_at"/>
  <arg name="refuse_arming_robot"/>
  <arg name="refuse_arming_reason"/>
  <arg name="summary_prefix"/>
  <arg name="quads"/>
  <arg name="autopilot"/>
  <arg name="output"/>
  <arg name="height" value="$(eval float(arg('z')) + int(arg('i')) * float(arg('z_step')))"/>

  <arg name="emulator_args" value="$(eval '--url udpout:127.0.0.1:%d --sysid %d --loss %s --duplicate %s --reorder %s
    --delay %s --seed %d --summary %s_emulator_%d.json --autopilot %s%s%s' % (int(arg('udp_base_port')) + int(arg('i')),
    int(arg('i')) + 1, arg('loss'), arg('duplicate'), arg('reorder'), arg('delay'),
    int(arg('seed')) * 100 + int(arg('i')) + 1, arg('summary_prefix'), int(arg('i')), arg('autopilot'),
    (' --cut-at %s' % arg('cut_at')) if int(arg('cut_robot')) == int(arg('i')) else '',
    (' --refuse-arming &quot;%s&quot;' % arg('refuse_arming_reason')) if int(arg('refuse_arming_robot')) == int(arg('i'))
    else ''))"/>
  <node pkg="swarm_coverage" type="field_emulator" name="quad_$(arg i)_emulator" output="$(arg output)"
        args="$(arg emulator_args)"/>

  <node if="$(eval arg('coverage') == 'online' and str(arg('quads')).lower() == 'true')" pkg="swarm_coverage"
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
  <node if="$(eval arg('coverage') == 'offline' and str(arg('quads')).lower() == 'true')" pkg="swarm_coverage"
        type="quadOffline"
        name="quad_$(arg i)_offline" output="$(arg output)">
    <param name="robot_id" value="$(arg i)"/>
    <param name="map" value="$(arg map)"/>
    <param name="z" value="$(arg height)"/>
  </node>

  <include if="$(eval int(arg('i')) > 0)" file="$(dirname)/field_emulated_robot.launch">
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
    <arg name="udp_base_port" value="$(arg udp_base_port)"/>
    <arg name="loss" value="$(arg loss)"/>
    <arg name="duplicate" value="$(arg duplicate)"/>
    <arg name="reorder" value="$(arg reorder)"/>
    <arg name="delay" value="$(arg delay)"/>
    <arg name="cut_robot" value="$(arg cut_robot)"/>
    <arg name="cut_at" value="$(arg cut_at)"/>
    <arg name="refuse_arming_robot" value="$(arg refuse_arming_robot)"/>
    <arg name="refuse_arming_reason" value="$(arg refuse_arming_reason)"/>
    <arg name="summary_prefix" value="$(arg summary_prefix)"/>
    <arg name="quads" value="$(arg quads)"/>
    <arg name="autopilot" value="$(arg autopilot)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
