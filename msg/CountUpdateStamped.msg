# One change of the shared coverage counts (thesis ch. 3, Fig. 3.1), carried on the global topic
# `updateLRTACount` by all four online algorithms (NC, LRTA*, EC, PatrolGRAPH*). Every robot publishes one
# per decision and applies every message it receives, its own echo included.
# Field for field the core struct swarm_coverage::CountUpdate (include/swarm_coverage/online/count_map.h),
# whose doc comment gives the delivery semantics; conversions: include/swarm_coverage/ros/conversions.h.
# (Named ...Stamped because the generated C++ type would otherwise collide with the core struct, both
# living in namespace swarm_coverage.)

# stamp: the decision time; frame_id unused
std_msgs/Header header
# sender id, 0..N-1
int32 robot
# sender's message number: 1, 2, ... (duplicates and losses are detected by it)
uint32 seq
# vertex id (row * width + col) where the sender decided
int32 from
# vertex id the sender moves to, a neighbour of `from`
int32 to
# added to the visit count c(to)
int32 visit_increment
# added to the edge count k(from, to) (Edge Counting, PatrolGRAPH*)
int32 edge_increment
# added to the departure count of `from` (PatrolGRAPH*)
int32 departure_increment
# new c_LRTA(from), merged by maximum; -1 when the message carries none
int32 lrta_value
