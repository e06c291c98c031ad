# Robot i is alive (issue 11), topic `quad_<i>/heartbeat`, latched, published by its coverage node (online quads,
# quadOffline). The first one (seq 1) is sent as soon as the node is up (its vehicle's first pose has arrived and
# the vehicle listens to its targets); one with `ready` true as soon as all its publishers and subscriptions are
# connected (online: every robot and the monitor on updateLRTACount): that is its announcement to the startup gate.
# Then one every ~heartbeat_period seconds of the robot's ROS clock. The failure detector judges the robot on these stamps and
# sequence numbers, not on how often other topics happen to be delivered (include/swarm_coverage/core/failure_detector.h).

# stamp: the robot's ROS time when it sent this (sim time under /use_sim_time)
std_msgs/Header header
# sender id, 0..N-1
int32 robot
# 1, 2, ... per robot process (gaps: lost heartbeats; 1 again: the node restarted)
uint32 seq
# true once the robot is ready (see above): the startup gate counts these
bool ready
# offline: the plan_id of the plan the robot flies (0: none yet), so kernelNode stops repeating a START or REPLAN the
# robot has; online: 0
uint32 plan_id
