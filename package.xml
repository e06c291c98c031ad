<?xml version="1.0"?>
<package format="3">
  <name>swarm_coverage</name>
  <version>0.1.0</version>
  <description>
    Complete and fast coverage of a disaster area by a swarm of MAVs: online real-time search
    (Node Counting, LRTA*, Edge Counting, PatrolGRAPH*) and offline min-max VRP planning, after
    F. Wanderlingh, "Swarm of autonomous MAVs in Urban Search and Rescue applications".
  </description>
  <maintainer email="swarm-coverage@example.org">swarm_coverage developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>eigen</depend>
  <depend>libpng-dev</depend>
  <depend>bullet</depend>
  <depend>libosmesa6-dev</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>

  <export>
    <!-- the nodelets of the coverage network (issue 11, launch/README.md) -->
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
