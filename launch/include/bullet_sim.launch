<!-- The Bullet simulator of online.launch / offline.launch (sim:=bullet): one bullet_sim node flies every robot's
     vehicle in one physics world over the map and is the run's /clock (use_sim_time). See
     include/swarm_coverage/ros/bullet_sim_node.h for every parameter. The parameters go into /bullet_sim/ (the
     node's private namespace); with nodelets:=true the including file loads swarm_coverage/BulletSim named
     bullet_sim into its manager instead of starting the node here. -->
<launch>
  <arg name="map"/>
  <arg name="robots"/>
  <arg name="starts"/>
  <arg name="z" doc="flight height of robot 0 [m]: vehicles spawn hovering at their quad node's height"/>
  <arg name="z_step" doc="robot i at z + i * z_step [m]"/>
  <arg name="rate_factor" default="0" doc="at most this many sim seconds per wall second; 0 = as fast as possible"/>
  <arg name="images_dir" default="" doc="end-of-run pictures (top_view.png, perspective_view.png, heat_map.png); empty: none"/>
  <arg name="building_height" default="10.0" doc="height of every building [m]"/>
  <arg name="physics_hz" default="500" doc="fixed physics rate [Hz]"/>
  <arg name="gains" default="$(find swarm_coverage)/config/controller_gains.yaml" doc="controller gains YAML"/>
  <arg name="pose_rate" default="25" doc="/clock and poses every 1/pose_rate s of sim time [Hz]"/>
  <arg name="frame_period_s" default="0" doc="a video frame into images_dir/frames every this many sim seconds; 0: none"/>
  <arg name="output" default="log"/>
  <arg name="nodelets" default="false" doc="true: only the parameters (the manager loads the nodelet)"/>

  <node unless="$(arg nodelets)" pkg="swarm_coverage" type="bullet_sim" name="bullet_sim" output="$(arg output)"/>
  <group ns="bullet_sim">
    <param name="map" value="$(arg map)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="starts" type="str" value="$(arg starts)"/>
    <param name="z" value="$(arg z)"/>
    <param name="z_step" value="$(arg z_step)"/>
    <param name="rate_factor" value="$(arg rate_factor)"/>
    <param name="images_dir" type="str" value="$(arg images_dir)"/>
    <param name="building_height" value="$(arg building_height)"/>
    <param name="physics_hz" value="$(arg physics_hz)"/>
    <param name="gains" value="$(arg gains)"/>
    <param name="frame_period_s" value="$(arg frame_period_s)"/>
    <param name="pose_rate" value="$(arg pose_rate)"/>
  </group>
</launch>
