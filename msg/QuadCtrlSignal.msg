# A command from kernelNode to one robot (or all), topic `quadCtrlSignal` (thesis Fig. 4.1, offline network).

uint8 START = 0
uint8 STOP = 1
uint8 REPLAN = 2
# robot = ALL_ROBOTS addresses every robot
int32 ALL_ROBOTS = -1

std_msgs/Header header
# START, STOP or REPLAN
uint8 command
# addressed robot id 0..N-1, or ALL_ROBOTS
int32 robot
# plan number, increased by kernelNode at every (re)plan; echoed in PathCompleted
uint32 plan_id
# the robot's path as vertex ids (row * width + col), its current vertex first; empty for STOP
int32[] path
