# The field bridge's view of vehicle `robot` (quad_<i>/state, issue 12, docs/field.md), published at 2 Hz and on
# every change of link, armed or mode. kernelNode and coverage_monitor treat a vehicle with in_plan false as a
# failed robot.
uint8 LINK_CONNECTING = 0   # no heartbeat yet
uint8 LINK_UP = 1           # heartbeats within ~link_timeout
uint8 LINK_LOST = 2         # silent for ~link_timeout: out of the plan for good
uint8 LINK_RECOVERED = 3    # heard again after LINK_LOST: its failsafe action is commanded; still out of the plan
Header header
int32 robot
uint8 link
bool in_plan                # false once lost, failed or out of the plan (left OFFBOARD/GUIDED): a failed robot
bool armed
string mode                 # autopilot mode as the bridge decoded it: OFFBOARD, GUIDED, AUTO.LAND, ...
string phase                # bridge sequence: connecting, takeoff, offboard, climbing, flying, out_of_plan, ending,
                            # ended, failed, ...
float32 battery_voltage     # [V], NaN when unknown
float32 battery_remaining   # [%], -1 when unknown
float32 heartbeat_age       # seconds since the vehicle's last heartbeat [s wall], -1 before the first
string last_error           # the last refused command (MAV_RESULT and STATUSTEXT), empty if none
