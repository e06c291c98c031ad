<!-- Real vehicles (issue 12, docs/field.md): the coverage network of online.launch or offline.launch, unchanged,
     flying PX4 (offboard) or ArduPilot Copter (GUIDED) vehicles over MAVLink 2 through field_bridge, from a YAML
     fleet file (config/fleets/example_px4_fleet.yaml: one entry per vehicle with its URL, system id, autopilot and
     origin). Wall time. The coverage node writes REPORT.coverage.json; field_bridge then commands every vehicle's
     end action (land or rtl), adds the link figures and writes `report`, and being required ends the launch.
     Quads on board: give `machines` (a launch file defining <machine> tags) and `quad_machines` (one machine name
     per robot, comma separated) to run robot i's coverage node on its companion computer (docs/field.md "Quads on
     board"). Read docs/field.md's pre-flight checklist before flying.
     Example: scripts/ros roslaunch swarm_coverage field.launch fleet:=$PWD/config/fleets/my_fleet.yaml robots:=3 \
                coverage:=offline map:=$PWD/maps/city_20x20.txt report:=/tmp/field.json -->
<launch>
  <arg name="fleet" doc="the YAML fleet file (required; docs/field.md)"/>
  <arg name="coverage" default="offline" doc="online | offline"/>
  <arg name="map" default="$(find swarm_coverage)/maps/omega2_6x6.txt" doc="map file (any format of map_io)"/>
  <arg name="robots" doc="number of robots: the fleet file's number of vehicles (checked by the bridge)"/>
  <arg name="algorithm" default="$(eval 'nc' if arg('coverage') == 'online' else '')"
       doc="online: nc | lrta | ec | pg; offline: kernelNode's planner (empty: its default)"/>
  <arg name="min_visits" default="1" doc="visits every free cell needs (online)"/>
  <arg name="starts" default="" doc="comma list of start vertices, one per robot (where each vehicle stands)"/>
  <arg name="sim" default="field" doc="accepted for symmetry with online/offline.launch: only field"/>
  <arg name="report" default="$(optenv ROS_HOME /tmp)/field_report.json" doc="result JSON path"/>
  <arg name="seed" default="0" doc="online tie-breaking seed"/>
  <arg name="z" default="3.0" doc="flight height of robot 0 [m] (a fleet entry's flight_height is its take-off height)"/>
  <arg name="z_step" default="1.0" doc="robot i flies at z + i * z_step [m]: a height per vehicle"/>
  <arg name="time_limit" default="2" doc="offline planner budget [s wall]"/>
  <arg name="link_timeout" default="3.0" doc="a vehicle whose heartbeat is silent this long is lost [s]"/>
  <arg name="connect_timeout" default="60" doc="a vehicle not heard within this many s fails [s]"/>
  <arg name="bounds_margin" default="0.0" doc="targets may leave the map's bounds by this much [m]"/>
  <arg name="max_height" default="30.0" doc="targets above this height are refused [m]"/>
  <arg name="timeout" default="1800" doc="online: the monitor gives up after this many s; offline: kernelNode's"/>
  <arg name="robot_timeout" default="10" doc="offline: kernelNode's ~timeout (a silent quadOffline) [s]"/>
  <arg name="machines" default="" doc="a launch file with the machine tags of the companion computers (or empty)"/>
  <arg name="quad_machines" default="" doc="machine of robot i's coverage node, comma separated (empty: this one)"/>
  <arg name="output" default="log" doc="screen | log"/>

  <arg name="sim_ok" value="$(eval True if arg('sim') == 'field' else (x for x in ()).throw(ValueError(
    'field.launch: bad arg sim:=%s (only field)' % arg('sim'))))"/>
  <arg name="coverage_ok" value="$(eval True if arg('coverage') in ('online', 'offline') else (x for x in ()).throw(
    ValueError('field.launch: bad arg coverage:=%s (one of: online, offline)' % arg('coverage'))))"/>
  <include file="$(dirname)/include/check_args.launch">
    <arg name="launch" value="field.launch"/>
    <arg name="robots" value="$(arg robots)"/>
    <arg name="sim" value="kinematic"/>
    <arg name="algorithm" value="$(arg algorithm)"/>
    <arg name="algorithms" value="$(eval 'nc,lrta,ec,pg' if arg('coverage') == 'online' else
      ',greedy-nn,greedy-astar,greedy-fw,greedy-fw-fast,improved,partition')"/>
  </include>
  <include if="$(eval arg('machines') != '')" file="$(arg machines)"/>
  <arg name="coverage_report" value="$(arg report).coverage.json"/>

  <param name="/use_sim_time" value="false"/>

  <node pkg="swarm_coverage" type="field_bridge" name="field_bridge" required="true" output="screen">
    <param name="map" value="$(arg map)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="starts" type="str" value="$(arg starts)"/>
    <param name="fleet" value="$(arg fleet)"/>
    <param name="z" value="$(arg z)"/>
    <param name="z_step" value="$(arg z_step)"/>
    <param name="link_timeout" value="$(arg link_timeout)"/>
    <param name="connect_timeout" value="$(arg connect_timeout)"/>
    <param name="bounds_margin" value="$(arg bounds_margin)"/>
    <param name="max_height" value="$(arg max_height)"/>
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

  <include file="$(dirname)/include/field_robot.launch">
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
    <arg name="quad_machines" value="$(arg quad_machines)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
