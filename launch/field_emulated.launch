<!-- Field chain on loopback (issue 12, docs/field.md): the coverage network of online.launch or offline.launch,
     unchanged, flying emulated PX4 vehicles through field_bridge over MAVLink 2. One field_emulator per robot
     (PX4 offboard semantics, the project's multirotor model, optional link faults) talks to the bridge on
     udpin:127.0.0.1:(udp_base_port + i). Wall time throughout (no /clock). The coverage node (coverage_monitor or
     kernelNode) writes its report to REPORT.coverage.json; the bridge then lands the vehicles, adds the link
     figures ("field") and writes `report`, and, being required, ends the launch.
     Example: scripts/ros roslaunch swarm_coverage field_emulated.launch coverage:=offline robots:=2 \
                starts:=0,35 report:=/tmp/field.json -->
<launch>
  <arg name="coverage" default="offline" doc="online | offline"/>
  <arg name="map" default="$(find swarm_coverage)/maps/omega2_6x6.txt" doc="map file (any format of map_io)"/>
  <arg name="robots" default="2" doc="number of robots (= emulated vehicles)"/>
  <arg name="algorithm" default="$(eval 'nc' if arg('coverage') == 'online' else '')"
       doc="online: nc | lrta | ec | pg; offline: kernelNode's planner (empty: its default)"/>
  <arg name="min_visits" default="1" doc="visits every free cell needs (online; offline covers once)"/>
  <arg name="starts" default="" doc="comma list of start vertices (one per robot, or one for all)"/>
  <arg name="sim" default="emulator" doc="accepted for symmetry with online/offline.launch: only emulator"/>
  <arg name="report" default="$(optenv ROS_HOME /tmp)/field_report.json" doc="result JSON path"/>
  <arg name="seed" default="0" doc="online tie-breaking seed; emulator i injects faults with seed*100+i+1"/>
  <arg name="z" default="1.0" doc="flight height of robot 0 [m]"/>
  <arg name="z_step" default="0.5" doc="robot i flies at z + i * z_step [m]"/>
  <arg name="time_limit" default="2" doc="offline planner budget [s wall]"/>
  <arg name="udp_base_port" default="14600" doc="vehicle i's link is udp 127.0.0.1:(udp_base_port + i)"/>
  <arg name="autopilot" default="px4" doc="what the emulators answer as: px4 (offboard) | ardupilot (Copter, GUIDED)"/>
  <arg name="link_timeout" default="3.0" doc="a vehicle whose heartbeat is silent this long is lost [s]"/>
  <arg name="end_wait" default="5.0" doc="how long field_bridge waits for the end actions' COMMAND_ACKs [s]"/>
  <arg name="command_attempts" default="5" doc="how often field_bridge sends a command without its COMMAND_ACK"/>
  <arg name="loss" default="0" doc="emulated link: probability a datagram is lost (each direction)"/>
  <arg name="duplicate" default="0" doc="emulated link: probability a datagram is sent twice"/>
  <arg name="reorder" default="0" doc="emulated link: probability a datagram is held behind the next one"/>
  <arg name="delay" default="0" doc="emulated link: delay of every datagram [s]"/>
  <arg name="cut_robot" default="-1" doc="this robot's link is cut cut_at s after it armed (-1: none)"/>
  <arg name="cut_at" default="10" doc="see cut_robot [s]"/>
  <arg name="refuse_arming_robot" default="-1" doc="this robot's emulator refuses to arm (-1: none)"/>
  <arg name="refuse_arming_reason" default="battery too low" doc="its STATUSTEXT reason"/>
  <arg name="summary_prefix" default="$(eval str(arg('report')).rpartition('.')[0] or str(arg('report')))"
       doc="emulator i writes its events to SUMMARY_PREFIX_emulator_I.json for robot I"/>
  <arg name="timeout" default="600" doc="online: the monitor gives up after this many s; offline: kernelNode's"/>
  <arg name="robot_timeout" default="10" doc="offline: kernelNode's ~timeout (a silent quadOffline) [s]"/>
  <arg name="required" default="true" doc="the bridge's exit ends the launch"/>
  <arg name="quads" default="true" doc="false: no coverage nodes for the robots here (they run on other machines:
       test/field/netns_multi_machine.py)"/>
  <arg name="output" default="log" doc="screen | log"/>

  <arg name="sim_ok" value="$(eval True if arg('sim') == 'emulator' else (x for x in ()).throw(ValueError(
    'field_emulated.launch: bad arg sim:=%s (only emulator)' % arg('sim'))))"/>
  <arg name="coverage_ok" value="$(eval True if arg('coverage') in ('online', 'offline') else (x for x in ()).throw(
    ValueError('field_emulated.launch: bad arg coverage:=%s (one of: online, offline)' % arg('coverage'))))"/>
  <include file="$(dirname)/include/check_args.launch">
    <arg name="launch" value="field_emulated.launch"/>
    <arg name="robots" value="$(arg robots)"/>
    <arg name="sim" value="kinematic"/>
    <arg name="algorithm" value="$(arg algorithm)"/>
    <arg name="algorithms" value="$(eval 'nc,lrta,ec,pg' if arg('coverage') == 'online' else
      ',greedy-nn,greedy-astar,greedy-fw,greedy-fw-fast,improved,partition')"/>
  </include>
  <arg name="coverage_report" value="$(arg report).coverage.json"/>

  <param name="/use_sim_time" value="false"/>

  <node pkg="swarm_coverage" type="field_bridge" name="field_bridge" required="$(arg required)" output="screen">
    <param name="map" value="$(arg map)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="starts" type="str" value="$(arg starts)"/>
    <param name="z" value="$(arg z)"/>
    <param name="z_step" value="$(arg z_step)"/>
    <param name="udp_base_port" value="$(arg udp_base_port)"/>
    <param name="link_timeout" value="$(arg link_timeout)"/>
    <param name="end_wait" value="$(arg end_wait)"/>
    <param name="command_attempts" value="$(arg command_attempts)"/>
    <param name="autopilot" value="$(arg autopilot)"/>
    <param name="coverage_report" value="$(arg coverage_report)"/>
    <param name="report" value="$(arg report)"/>
    <param name="algorithm" type="str" value="$(arg algorithm)"/>
  </node>

  <node if="$(eval arg('coverage') == 'online')" pkg="swarm_coverage" type="coverage_monitor"
        name="coverage_monitor" output="screen">
    <param name="map" value="$(arg map)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="starts" type="str" value="$(arg starts)"/>
    <param name="min_visits" value="$(arg min_visits)"/>
    <param name="algorithm" value="$(arg algorithm)"/>
    <param name="report" value="$(arg coverage_report)"/>
    <param name="timeout" value="$(arg timeout)"/>
    <param name="sim_kind" value="field"/>
  </node>
  <node if="$(eval arg('coverage') == 'offline')" pkg="swarm_coverage" type="kernelNode" name="kernelNode"
        output="screen">
    <param name="map" value="$(arg map)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="starts" type="str" value="$(arg starts)"/>
    <param name="algorithm" type="str" value="$(arg algorithm)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="min_visits" value="$(arg min_visits)"/>
    <param name="report" value="$(arg coverage_report)"/>
    <param name="timeout" value="$(arg robot_timeout)"/>
    <param name="run_timeout" value="$(arg timeout)"/>
    <param name="sim_kind" value="field"/>
  </node>

  <include file="$(dirname)/include/field_emulated_robot.launch">
    <arg name="i" value="$(eval int(arg('robots')) - 1)"/>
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
