<!-- The ground-station web console (issue 14; scripts/ground_station), included by online.launch and
     offline.launch when console:=true. It lingers `linger` s after the run so the report can be downloaded, and
     it is the required node then (the mission node's exit no longer ends the launch by itself). -->
<launch>
  <arg name="robots"/>
  <arg name="report"/>
  <arg name="images_dir"/>
  <arg name="address" default="127.0.0.1"/>
  <arg name="port" default="8080"/>
  <arg name="token" default=""/>
  <arg name="linger" default="30"/>
  <arg name="url_file" default=""/>
  <arg name="required" default="true"/>

  <node pkg="swarm_coverage" type="ground_station" name="ground_station" required="$(arg required)" output="screen">
    <param name="robots" value="$(arg robots)"/>
    <param name="report" type="str" value="$(arg report)"/>
    <param name="images_dir" type="str" value="$(arg images_dir)"/>
    <param name="address" type="str" value="$(arg address)"/>
    <param name="port" value="$(arg port)"/>
    <param name="token" type="str" value="$(arg token)"/>
    <param name="linger" value="$(arg linger)"/>
    <param name="url_file" type="str" value="$(arg url_file)"/>
  </node>
</launch>
