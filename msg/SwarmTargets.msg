# The targets of several robots in one message (issue 11, item 5), topic `swarm_targets`: the swarm host nodelet
# OnlineQuads answers each SwarmPoses message with one of these (the answers its robots would have sent one by one
# on `quad_<i>/target`); bullet_sim takes every entry as that robot's target, for its lock step too.

# stamp: the sender's ROS time; frame_id: the targets' frame
std_msgs/Header header
# robots[k] is the id (0..N-1) of the robot whose target is targets[k]
int32[] robots
# the point robot robots[k] flies to [m], yaw from the orientation, as on quad_<i>/target
geometry_msgs/Pose[] targets
