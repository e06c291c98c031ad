# A robot's report to kernelNode, topic `pathCompleted` (thesis Fig. 4.1, offline network).

uint8 COMPLETED = 0
uint8 ABORTED = 1
uint8 FAILED = 2

std_msgs/Header header
# reporting robot id 0..N-1
int32 robot
# the plan_id of the QuadCtrlSignal whose path this is about
uint32 plan_id
# COMPLETED (path flown to its end), ABORTED (stopped by a STOP/REPLAN) or FAILED (cannot continue)
uint8 status
