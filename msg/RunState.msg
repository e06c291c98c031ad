# The state of a run (issue 11), topic `run_state`, latched, published by the run's required node (the gatekeeper:
# coverage_monitor online, kernelNode offline). WAITING while it waits for every robot's first heartbeat on
# quad_<i>/heartbeat; STARTED once all came (sim_clock and bullet_sim advance /clock only from then on, and the
# gatekeeper's timeouts count from then); ENDED just before the gatekeeper exits: every node of the run exits on it.

uint8 WAITING = 0
uint8 STARTED = 1
uint8 ENDED = 2

# stamp: ROS time of the change
std_msgs/Header header
uint8 state
# ENDED: the report's ended_by (coverage, timeout, startup_timeout, ...); empty otherwise
string ended_by
# the robots that never announced themselves ready (ENDED by startup_timeout); empty otherwise
int32[] not_ready
