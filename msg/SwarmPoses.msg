# Every vehicle's pose of one simulator step in one message (issue 11, item 5), topic `swarm_poses`, published by
# bullet_sim beside the per-robot `quad_<i>/pose` whenever it has a subscriber: the swarm host nodelet OnlineQuads
# takes its robots' poses from it, one callback per step instead of one per robot. A crashed vehicle is left out.

# stamp: the clock of the step (sim time); frame_id: the poses' frame (bullet_sim's ~frame_id)
std_msgs/Header header
# robots[k] is the id (0..N-1) of the vehicle whose pose is poses[k]
int32[] robots
# position [m] and attitude (body to world) of each vehicle, as on quad_<i>/pose
geometry_msgs/Pose[] poses
