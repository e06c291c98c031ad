<!-- The nodelets of the coverage network (issue 11; src/ros/nodelets, launch/README.md "Nodelet layout"). Each
     reads the private parameters of the executable of the same name; the swarm hosts put every robot (vehicle)
     of a run into one nodelet. -->
<library path="lib/libswarm_coverage_nodelets">
  <class name="swarm_coverage/CoverageMonitor" type="swarm_coverage::CoverageMonitorNodelet" base_class_type="nodelet::Nodelet">
    <description>coverage_monitor: true counts, live coverage and the report of an online run; ends the run.</description>
  </class>
  <class name="swarm_coverage/KernelNode" type="swarm_coverage::KernelNodelet" base_class_type="nodelet::Nodelet">
    <description>kernelNode: plans, commands the offline robots, replans, writes the report; ends the run.</description>
  </class>
  <class name="swarm_coverage/SimClock" type="swarm_coverage::SimClockNodelet" base_class_type="nodelet::Nodelet">
    <description>sim_clock: /clock faster than real time (sim:=kinematic).</description>
  </class>
  <class name="swarm_coverage/BulletSim" type="swarm_coverage::BulletSimNodelet" base_class_type="nodelet::Nodelet">
    <description>bullet_sim: the Bullet simulator of every vehicle and the run's /clock (sim:=bullet).</description>
  </class>
  <class name="swarm_coverage/KinematicVehicle" type="swarm_coverage::KinematicVehicleNodelet" base_class_type="nodelet::Nodelet">
    <description>kinematic_vehicle: one straight-line vehicle stand-in (~robot_id).</description>
  </class>
  <class name="swarm_coverage/KinematicVehicles" type="swarm_coverage::KinematicVehiclesNodelet" base_class_type="nodelet::Nodelet">
    <description>kinematic_vehicles: every straight-line vehicle stand-in of a run (~robots).</description>
  </class>
  <class name="swarm_coverage/QuadOffline" type="swarm_coverage::OfflineQuadNodelet" base_class_type="nodelet::Nodelet">
    <description>quadOffline: one robot of the offline network.</description>
  </class>
  <class name="swarm_coverage/QuadNodeCount" type="swarm_coverage::QuadNodeCountNodelet" base_class_type="nodelet::Nodelet">
    <description>quadNodeCount: one online robot, Node Counting.</description>
  </class>
  <class name="swarm_coverage/QuadLRTA" type="swarm_coverage::QuadLRTANodelet" base_class_type="nodelet::Nodelet">
    <description>quadLRTA: one online robot, LRTA*.</description>
  </class>
  <class name="swarm_coverage/QuadEdgeCount" type="swarm_coverage::QuadEdgeCountNodelet" base_class_type="nodelet::Nodelet">
    <description>quadEdgeCount: one online robot, Edge Counting.</description>
  </class>
  <class name="swarm_coverage/QuadPatrolGRAPH" type="swarm_coverage::QuadPatrolGRAPHNodelet" base_class_type="nodelet::Nodelet">
    <description>quadPatrolGRAPH: one online robot, PatrolGRAPH*.</description>
  </class>
  <class name="swarm_coverage/OnlineQuads" type="swarm_coverage::OnlineQuadsNodelet" base_class_type="nodelet::Nodelet">
    <description>Every online robot of a run (~robots, ~algorithm, ~z, ~z_step and the quad parameters).</description>
  </class>
  <class name="swarm_coverage/OfflineQuads" type="swarm_coverage::OfflineQuadsNodelet" base_class_type="nodelet::Nodelet">
    <description>Every offline robot of a run (~robots, ~map, ~z, ~z_step, ~control_mode).</description>
  </class>
</library>
