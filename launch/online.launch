<!-- Online coverage (thesis ch. 3, Fig. 3.1): one quad node per robot (NC, LRTA*, EC or PatrolGRAPH*) sharing
     the global topic updateLRTACount, one vehicle stand-in per robot, and the coverage monitor, which writes
     the result JSON to `report` and ends the run when every free cell is visited `min_visits` times.
     sim:=bullet replaces the stand-ins and sim_clock by one bullet_sim node (include/bullet_sim.launch): the
     Bullet multirotor simulator of every vehicle, the run's /clock, and the end-of-run pictures in images_dir,
     which the monitor lists in the report with the simulator's figures (its FinishSim service).
     nodelets:=true (the default) runs all of them as nodelets in one process, swarm_manager: every robot in one
     OnlineQuads nodelet, every kinematic vehicle in one KinematicVehicles nodelet, so a run of any size is a
     handful of processes; nodelets:=false starts one process per node as before (include/robot.launch per robot).
     Headless; topics for rviz: coverage, count_map, quad_<i>/trail, quad_<i>/pose, quad_<i>/target.
     Example: scripts/ros roslaunch swarm_coverage online.launch map:=$PWD/maps/city_20x20.txt robots:=6 -->
<launch>
  <arg name="map" default="$(find swarm_coverage)/maps/omega2_6x6.txt" doc="map file (any format of map_io)"/>
  <arg name="robots" default="3" doc="number of robots"/>
  <arg name="algorithm" default="nc" doc="nc | lrta | ec | pg"/>
  <arg name="min_visits" default="1" doc="visits every free cell needs (thesis eq. 5.1)"/>
  <arg name="starts" default="" doc="comma list of start vertices (one per robot, or one for all); empty: the first free cell"/>
  <arg name="sim" default="bullet" doc="vehicles: bullet (the Bullet multirotor sim, default) | kinematic (fast straight-line stand-ins)"/>
  <arg name="report" default="$(optenv ROS_HOME /tmp)/online_report.json" doc="result JSON path"/>
  <arg name="seed" default="0" doc="tie-breaking seed of the run"/>
  <arg name="z" default="1.0" doc="flight height of robot 0 [m]"/>
  <arg name="z_step" default="0.5" doc="robot i flies at z + i * z_step [m]"/>
  <arg name="control_mode" default="sim" doc="sim | field (waypoint planner, thesis 2.1)"/>
  <arg name="speed" default="2.0" doc="kinematic vehicle speed [m/s]"/>
  <arg name="use_sim_time" default="true" doc="run on sim_clock's /clock"/>
  <arg name="rate_factor" default="$(eval 20 if arg('sim') == 'kinematic' else 0)"
       doc="sim seconds per wall second (kinematic: sim_clock's; bullet: at most this, 0 = as fast as possible)"/>
  <arg name="images_dir"
       default="$(eval (lambda d, s, b: d + s + (b.rpartition('.')[0] or b) + '_images')(*str(arg('report')).rpartition('/')))"
       doc="sim:=bullet: the end-of-run pictures go here (listed in the report's images); default: the report's path
            without the extension of its file name, + _images"/>
  <arg name="building_height" default="10.0" doc="sim:=bullet: height of every building [m]"/>
  <arg name="physics_hz" default="500" doc="sim:=bullet: physics rate [Hz]"/>
  <arg name="frame_period_s" default="0" doc="sim:=bullet: a video frame every this many sim seconds (0: none)"/>
  <arg name="timeout" default="600" doc="the monitor gives up after this many sim seconds"/>
  <arg name="startup_timeout" default="120" doc="[s wall] the run ends (ended_by startup_timeout) unless every robot is ready by then"/>
  <arg name="allow_unreachable" default="false" doc="cover only the part the starts reach"/>
  <arg name="required" default="true" doc="the monitor's exit ends the launch (rostests set false)"/>
  <arg name="output" default="log" doc="screen | log"/>
  <arg name="console" default="false" doc="start the ground-station web console (include/ground_station.launch)"/>
  <arg name="console_address" default="127.0.0.1" doc="console: address to bind (any other than loopback needs the token to read too)"/>
  <arg name="console_port" default="8080" doc="console: TCP port (0: a free one, written to console_url_file)"/>
  <arg name="console_token" default="" doc="console: the token controls need (empty: a random one, printed)"/>
  <arg name="console_linger" default="30" doc="console: seconds it stays up after the run, for the downloads"/>
  <arg name="console_url_file" default="" doc="console: if set, 'URL TOKEN' is written there"/>
  <arg name="start_held" default="false" doc="the quads wait at their starts for the console's start"/>
  <arg name="drop_probability" default="0"
       doc="message-loss fault: each quad drops each update of another robot with this probability (seeded by seed); counted in the report's dropped_updates"/>
  <arg name="latency_log_dir" default="" doc="if set (an existing folder): every quad writes its wall publish and receive
       times on updateLRTACount to DIR/quad_i_updates.csv (update latency, scripts/bench-swarm); empty: off"/>
  <arg name="nodelets" default="true" doc="true: every node a nodelet of one swarm_manager process; false: one process per node"/>
  <arg name="worker_threads" default="4" doc="nodelets:=true: the manager's callback threads (its ~num_worker_threads)"/>
  <arg name="swarm_poses" default="true" doc="nodelets:=true and sim:=bullet: the robots and the monitor take their poses from one swarm_poses message per step, and the robots answer with one swarm_targets message (false: quad_&lt;i&gt;/pose and quad_&lt;i&gt;/target per robot)"/>
  <arg name="monitor_swarm_poses" default="$(arg swarm_poses)" doc="the monitor's part of swarm_poses alone (to measure the two levers one at a time)"/>

  <!-- a bad robots, sim or algorithm value ends roslaunch here, before any node starts -->
  <include file="$(dirname)/include/check_args.launch">
    <arg name="launch" value="online.launch"/>
    <arg name="robots" value="$(arg robots)"/>
    <arg name="sim" value="$(arg sim)"/>
    <arg name="algorithm" value="$(arg algorithm)"/>
    <arg name="algorithms" value="nc,lrta,ec,pg"/>
  </include>

  <!-- read by every quad node (OnlineQuadParams ~latency_log), however it is started -->
  <param if="$(eval arg('latency_log_dir') != '')" name="/latency_log_dir" value="$(arg latency_log_dir)"/>

  <!-- sim:=bullet: bullet_sim is the clock (always sim time) and flies every vehicle -->
  <param unless="$(eval arg('sim') == 'bullet')" name="/use_sim_time" value="$(arg use_sim_time)"/>
  <param if="$(eval arg('sim') == 'bullet')" name="/use_sim_time" value="true"/>
  <arg name="with_clock" value="$(eval arg('sim') == 'kinematic' and arg('use_sim_time'))"/>
  <group if="$(arg with_clock)" ns="sim_clock">
    <param name="rate_factor" value="$(arg rate_factor)"/>
    <param name="robots" value="$(arg robots)"/>
  </group>
  <node if="$(eval arg('with_clock') and not arg('nodelets'))" pkg="swarm_coverage" type="sim_clock"
        name="sim_clock" output="$(arg output)"/>
  <include if="$(eval arg('sim') == 'bullet')" file="$(dirname)/include/bullet_sim.launch">
    <arg name="map" value="$(arg map)"/>
    <arg name="robots" value="$(arg robots)"/>
    <arg name="starts" value="$(arg starts)"/>
    <arg name="z" value="$(arg z)"/>
    <arg name="z_step" value="$(arg z_step)"/>
    <arg name="rate_factor" value="$(arg rate_factor)"/>
    <arg name="images_dir" value="$(arg images_dir)"/>
    <arg name="building_height" value="$(arg building_height)"/>
    <arg name="physics_hz" value="$(arg physics_hz)"/>
    <arg name="frame_period_s" value="$(arg frame_period_s)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
  </include>

  <!-- the mission node (its parameters in its private namespace, for both layouts) -->
  <node unless="$(arg nodelets)" pkg="swarm_coverage" type="coverage_monitor" name="coverage_monitor"
        required="$(eval arg('required') and not arg('console'))" output="screen"/>
  <group ns="coverage_monitor">
    <param name="map" value="$(arg map)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="starts" type="str" value="$(arg starts)"/>
    <param name="min_visits" value="$(arg min_visits)"/>
    <param name="algorithm" value="$(arg algorithm)"/>
    <param name="report" value="$(arg report)"/>
    <param name="timeout" value="$(arg timeout)"/>
    <param name="sim_kind" value="$(arg sim)"/>
    <param name="startup_timeout" value="$(arg startup_timeout)"/>
    <param name="allow_unreachable" value="$(arg allow_unreachable)"/>
    <param name="sim_service" type="str" value="$(eval 'finish_sim' if arg('sim') == 'bullet' else '')"/>
    <param name="swarm_poses" value="$(eval arg('monitor_swarm_poses') and arg('sim') == 'bullet' and arg('nodelets'))"/>
  </group>

  <include if="$(arg console)" file="$(dirname)/include/ground_station.launch">
    <arg name="robots" value="$(arg robots)"/>
    <arg name="report" value="$(arg report)"/>
    <arg name="images_dir" value="$(arg images_dir)"/>
    <arg name="address" value="$(arg console_address)"/>
    <arg name="port" value="$(arg console_port)"/>
    <arg name="token" value="$(arg console_token)"/>
    <arg name="linger" value="$(arg console_linger)"/>
    <arg name="url_file" value="$(arg console_url_file)"/>
    <arg name="required" value="$(arg required)"/>
  </include>

  <!-- nodelets:=true: one manager process; vehicles first (their first poses are latched), the clock last -->
  <group if="$(arg nodelets)">
    <node pkg="swarm_coverage" type="swarm_manager" name="swarm_manager"
          required="$(eval arg('required') and not arg('console'))" output="screen">
      <param name="num_worker_threads" value="$(arg worker_threads)"/>
      <param name="nodelets" value="$(eval ' '.join(
          (['kinematic_vehicles=swarm_coverage/KinematicVehicles'] if arg('sim') == 'kinematic' else
           ['bullet_sim=swarm_coverage/BulletSim']) +
          ['online_quads=swarm_coverage/OnlineQuads', 'coverage_monitor=swarm_coverage/CoverageMonitor'] +
          (['sim_clock=swarm_coverage/SimClock'] if arg('with_clock') else [])))"/>
    </node>
    <group ns="online_quads">
      <param name="algorithm" value="$(arg algorithm)"/>
      <param name="robots" value="$(arg robots)"/>
      <param name="map" value="$(arg map)"/>
      <param name="z" value="$(arg z)"/>
      <param name="z_step" value="$(arg z_step)"/>
      <param name="control_mode" value="$(arg control_mode)"/>
      <param name="starts" type="str" value="$(arg starts)"/>
      <param name="min_visits" value="$(arg min_visits)"/>
      <param name="seed" value="$(arg seed)"/>
      <param name="allow_unreachable" value="$(arg allow_unreachable)"/>
      <param name="start_held" value="$(arg start_held)"/>
      <param name="drop_probability" type="double" value="$(arg drop_probability)"/>
      <param name="swarm_poses" value="$(eval arg('swarm_poses') and arg('sim') == 'bullet')"/>
    </group>
    <group if="$(eval arg('sim') == 'kinematic')" ns="kinematic_vehicles">
      <param name="robots" value="$(arg robots)"/>
      <param name="map" value="$(arg map)"/>
      <param name="starts" type="str" value="$(arg starts)"/>
      <param name="speed" value="$(arg speed)"/>
    </group>
  </group>

  <!-- nodelets:=false: robots robots-1 .. 0, one quad and one vehicle process each; robot.launch includes itself
       with i - 1 -->
  <include unless="$(arg nodelets)" file="$(dirname)/include/robot.launch">
    <arg name="i" value="$(eval int(arg('robots')) - 1)"/>
    <arg name="executable" value="$(eval {'nc': 'quadNodeCount', 'lrta': 'quadLRTA', 'ec': 'quadEdgeCount', 'pg': 'quadPatrolGRAPH'}[arg('algorithm')])"/>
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
