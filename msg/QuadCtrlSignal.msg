# A command from kernelNode to one robot (or all), topic `quadCtrlSignal` (thesis Fig. 4.1, offline network).
# The online coverage monitor publishes it too (HOLD .. LAND and STOP only), relaying the ground station's
# mission commands (srv/MissionCommand.srv) to the online quads.

uint8 START = 0
uint8 STOP = 1
uint8 REPLAN = 2
# Mission commands of the ground station (issue 14), sent by kernelNode or the online monitor only:
# HOLD: finish the current move, then hover there until RESUME
uint8 HOLD = 3
# RESUME: go on after HOLD (online: also START of a run launched held, ~start_held)
uint8 RESUME = 4
# RETURN: give up the mission, finish the current move, fly the shortest street path back to the start vertex
uint8 RETURN = 5
# LAND: give up the mission, finish the current move, descend to the ground (z = 0) there
uint8 LAND = 6
# robot = ALL_ROBOTS addresses every robot
int32 ALL_ROBOTS = -1

std_msgs/Header header
# START, STOP, REPLAN, HOLD, RESUME, RETURN or LAND
uint8 command
# addressed robot id 0..N-1, or ALL_ROBOTS
int32 robot
# plan number, increased by kernelNode at every (re)plan; echoed in PathCompleted
uint32 plan_id
# the robot's path as vertex ids (row * width + col), its current vertex first; empty for STOP
int32[] path
