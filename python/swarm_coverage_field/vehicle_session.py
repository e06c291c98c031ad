"""VehicleSession: the field bridge's flight sequence for one vehicle (issue 12, docs/field.md "Sequence"),
independent of ROS and of the transport (any VehicleLink). Call tick(now) at the bridge's rate.

PX4 (offboard): HEARTBEAT -> SET_MESSAGE_INTERVAL -> first LOCAL_POSITION_NED -> stream the take-off setpoint
(current x, y at the flight height) -> after `offboard_warmup` s of streaming, mode OFFBOARD -> arm -> climb ->
flying (the latest quad_<i>/target, streamed at `setpoint_rate`).
ArduPilot (GUIDED): HEARTBEAT -> SET_MESSAGE_INTERVAL -> position -> mode GUIDED -> arm -> NAV_TAKEOFF -> climb
-> flying (setpoints as above).
Every command is repeated every `command_retry` s until its COMMAND_ACK arrives (at most `command_attempts`
times); a refused ACK ends the session in phase 'failed' with the MAV_RESULT and the vehicle's last STATUSTEXT.
A flying vehicle seen out of OFFBOARD (GUIDED) for `mode_grace` s (its own failsafe, or a pilot's mode switch)
is 'out_of_plan': the bridge stops streaming to it and the coverage nodes treat it as failed.
A heartbeat silent for `link_timeout` s makes the vehicle 'lost': it leaves the plan for good; if it is heard
again the session commands its `failsafe` action (land, rtl or hold) until acknowledged.
"""
import math

from swarm_coverage_field.coordinates import enu_yaw_to_ned

LINK_CONNECTING, LINK_UP, LINK_LOST, LINK_RECOVERED = 0, 1, 2, 3
TELEMETRY_RATES = {'LOCAL_POSITION_NED': 20.0, 'GLOBAL_POSITION_INT': 5.0, 'SYS_STATUS': 2.0}


class VehicleConfig(object):
    """One fleet entry, validated by fleet.py."""

    def __init__(self, robot, url, sysid, autopilot, origin, flight_height, failsafe='land', end_action='land'):
        self.robot = robot
        self.url = url
        self.sysid = sysid
        self.autopilot = autopilot
        self.origin = origin
        self.flight_height = flight_height
        self.failsafe = failsafe
        self.end_action = end_action
        self.baud = 57600  # serial links only


class SessionTiming(object):
    """The bridge's timing parameters [s] and rates [Hz] (validated by fleet.read_bridge_params)."""

    def __init__(self, link_timeout=3.0, connect_timeout=60.0, setpoint_rate=20.0, offboard_warmup=1.5,
                 command_retry=1.0, command_attempts=5, climb_tolerance=0.3, mode_grace=2.0):
        self.link_timeout = link_timeout
        self.connect_timeout = connect_timeout
        self.setpoint_rate = setpoint_rate
        self.offboard_warmup = offboard_warmup
        self.command_retry = command_retry
        self.command_attempts = command_attempts
        self.climb_tolerance = climb_tolerance
        self.mode_grace = mode_grace  # [s] a flying vehicle seen out of its mode this long is out of the plan


class VehicleSession(object):
    STATUSTEXT_GRACE = 1.0  # [s] wait for the reason of a refused command
    FLYING_MODE = {'px4': 'OFFBOARD', 'ardupilot': 'GUIDED'}

    def __init__(self, config, link, frame, timing, start_time):
        self.config = config
        self.link = link
        self.frame = frame  # coordinates.LocalFrame
        self.timing = timing
        self.phase = 'connecting'
        self.link_state = LINK_CONNECTING
        self.error = ''
        self.events = []  # (time, text)
        self.refused_targets = 0
        self.setpoints_sent = 0
        self._start = start_time
        self._target_local = None   # (n, e, d) of the latest accepted quad target
        self._target_yaw = 0.0
        self._hold_local = None     # take-off setpoint
        self._stream_since = None
        self._last_setpoint = None
        self._last_heartbeat_sent = None
        self._pending = None        # [name, params, command id, first sent, last sent, attempts, on_accept]
        self.lost_at = None
        self.end_result = None
        self._refusal = None        # (command name, MAV_RESULT name, first sent, deadline) of a refused command
        self._mode_left_at = None   # when a flying vehicle was first seen out of OFFBOARD / GUIDED
        self._flying_since = None   # when the vehicle reached its flight height (phase flying)

    # --- inputs ---
    def set_target(self, point_map_enu, yaw_enu=0.0):
        """A quad_<i>/target in the map frame [m] (validated by the bridge). Used once the vehicle flies."""
        self._target_local = self.frame.map_to_local(point_map_enu)
        self._target_yaw = enu_yaw_to_ned(yaw_enu)

    def pose_map(self):
        """The vehicle's position in the map frame [m], or None when unknown or lost."""
        position = self.link.telemetry.position_ned
        if position is None or self.link_state in (LINK_LOST, LINK_RECOVERED):
            return None
        return self.frame.local_to_map(position)

    @property
    def in_plan(self):
        """False once the vehicle failed or was lost: the coverage nodes must treat it as a failed robot."""
        return self.link_state not in (LINK_LOST, LINK_RECOVERED) and self.phase not in ('failed', 'out_of_plan')

    # --- the sequence ---
    def _event(self, now, text):
        self.events.append((round(now - self._start, 3), text))

    def _fail(self, now, reason):
        self.phase = 'failed'
        self.error = reason
        self._pending = None
        self._event(now, 'failed: ' + reason)

    def _command(self, now, name, params=(), on_accept=None):
        command = self.link.send_command(name, params)
        self._pending = [name, params, command, now, now, 1, on_accept]

    def _check_pending(self, now):
        """Resends or resolves the pending command. Returns True while one is pending."""
        if self._pending is None:
            return False
        name, params, command, first, last, attempts, on_accept = self._pending
        ack = self.link.pop_ack(command)
        if ack is not None and ack.result == 5:  # MAV_RESULT_IN_PROGRESS: wait for the final answer
            ack = None
            self._pending[4] = now
        if ack is not None:
            self._pending = None
            if ack.accepted:
                self._event(now, '%s accepted' % name)
                if on_accept:
                    on_accept(now)
            else:
                # The vehicle's reason (STATUSTEXT) is sent just before the ACK; on a lossy link give it a moment.
                self._refusal = (name, ack.result_name, first, now + self.STATUSTEXT_GRACE)
                self._check_refusal(now)
            return self._pending is not None
        if now - last >= self.timing.command_retry:
            if attempts >= self.timing.command_attempts:
                self._fail(now, '%s: no COMMAND_ACK after %d attempts' % (name, attempts))
                return False
            self.link.send_command(name, params)
            self._pending[4], self._pending[5] = now, attempts + 1
        return True

    def _check_refusal(self, now):
        """Ends the session once the refused command's STATUSTEXT came or the grace time passed."""
        name, result_name, first, deadline = self._refusal
        text = self.link.last_status_text(since=first - 1.0)
        if text or now >= deadline:
            self._refusal = None
            self._fail(now, '%s refused: %s%s' % (name, result_name, (" (STATUSTEXT '%s')" % text) if text else
                                                  ' (no STATUSTEXT)'))

    def _stream(self, now, setpoint, yaw):
        period = 1.0 / self.timing.setpoint_rate
        # due times on a fixed grid, so the mean rate is setpoint_rate whatever the bridge's loop rate
        if self._last_setpoint is None or now >= self._last_setpoint + period:
            self.link.send_position_target(setpoint, yaw)
            self.setpoints_sent += 1
            grid = self._last_setpoint + period if self._last_setpoint is not None else now
            self._last_setpoint = grid if now - grid < period else now
            if self._stream_since is None:
                self._stream_since = now

    def end(self, now):
        """The run is over: command the end action (land or rtl)."""
        if self.phase in ('failed', 'ended', 'ending', 'out_of_plan') or self.link_state != LINK_UP:
            return
        self.phase = 'ending'
        self._command(now, self.config.end_action, on_accept=lambda t: self._ended(t, 'accepted'))

    def _ended(self, now, result):
        self.phase = 'ended'
        self.end_result = result

    def tick(self, now):
        t = self.link.telemetry
        self.link.poll(now)
        if self._last_heartbeat_sent is None or now - self._last_heartbeat_sent >= 1.0:
            self.link.send_heartbeat()
            self._last_heartbeat_sent = now
        age = t.heartbeat_age(now)

        # link state
        if self.link_state == LINK_CONNECTING:
            if age is not None:
                self.link_state = LINK_UP
                self._event(now, 'heartbeat (mode %s)' % t.mode)
            elif now - self._start > self.timing.connect_timeout:
                if self.phase != 'failed':
                    self._fail(now, 'no HEARTBEAT from system %d within %.0f s' % (self.config.sysid,
                                                                                    self.timing.connect_timeout))
                return
            else:
                return
        if self.link_state == LINK_UP and age > self.timing.link_timeout:
            self.link_state = LINK_LOST
            self.lost_at = now
            self._pending = None
            self._event(now, 'link lost: no heartbeat for %.1f s' % self.timing.link_timeout)
            return
        if self.link_state == LINK_LOST:
            if age <= self.timing.link_timeout:
                self.link_state = LINK_RECOVERED
                self._event(now, 'heard again: commanding failsafe %s' % self.config.failsafe)
                self._command(now, self.config.failsafe, on_accept=lambda t_: self._ended(t_, 'failsafe accepted'))
            return
        if self.link_state == LINK_RECOVERED:
            if self._pending is not None and self.phase != 'failed':
                self._check_pending(now)
            return

        if self._refusal is not None:
            self._check_refusal(now)
            return
        if self._check_pending(now) or self.phase in ('failed', 'ended', 'ending', 'out_of_plan'):
            streaming = self.config.autopilot == 'px4' or self.phase == 'flying'
            if streaming and self.phase in ('takeoff', 'offboard', 'arming', 'flying', 'climbing') and \
                    self._hold_local:
                self._stream(now, self._setpoint(), self._target_yaw)
            return

        if self.phase == 'connecting':
            self.link.request_telemetry(TELEMETRY_RATES)
            self.phase = 'waiting_position'
        if self.phase == 'waiting_position':
            if t.position_ned is None:
                return
            n, e, _ = t.position_ned
            self._hold_local = (n, e, -self.config.flight_height)
            self.phase = 'takeoff' if self.config.autopilot == 'px4' else 'guided'
            self._event(now, 'position (%.2f, %.2f, %.2f) NED' % t.position_ned)
        if self.phase == 'guided':  # ArduPilot: GUIDED, arm, NAV_TAKEOFF, then setpoints
            self.phase = 'arming'
            self._command(now, 'offboard', on_accept=lambda t_: self._command(
                t_, 'arm', on_accept=lambda t2: self._command(t2, 'takeoff', [self.config.flight_height],
                                                              on_accept=self._climbing)))
            return
        if self.phase == 'takeoff':  # PX4: stream first, then OFFBOARD, then arm
            self._stream(now, self._hold_local, self._target_yaw)
            if now - self._stream_since >= self.timing.offboard_warmup:
                self.phase = 'offboard'
                self._command(now, 'offboard', on_accept=lambda t_: self._command(t_, 'arm',
                                                                                   on_accept=self._climbing))
            return
        if self.phase == 'climbing':
            if self.config.autopilot == 'px4':
                self._stream(now, self._hold_local, self._target_yaw)
            if t.position_ned and abs(t.position_ned[2] - self._hold_local[2]) < self.timing.climb_tolerance:
                self.phase = 'flying'
                self._flying_since = now
                self._event(now, 'at flight height')
            return
        if self.phase == 'flying':
            # the vehicle left the mode the bridge flies it in: its own failsafe or a pilot took over. Judged only on
            # heartbeats that came after the climb: through a lossy link the newest one can still be from before
            # OFFBOARD, and a stale mode is no change of mode (field_offline_lossy saw one taken out of the plan)
            fresh = t.last_heartbeat is not None and t.last_heartbeat >= self._flying_since
            if fresh and t.mode != self.FLYING_MODE[self.config.autopilot]:
                if self._mode_left_at is None:
                    self._mode_left_at = now
                elif now - self._mode_left_at >= self.timing.mode_grace:
                    self.phase = 'out_of_plan'
                    self.error = 'left %s: mode %s' % (self.FLYING_MODE[self.config.autopilot], t.mode)
                    self._event(now, self.error)
                    return
            elif t.mode == self.FLYING_MODE[self.config.autopilot]:
                self._mode_left_at = None
            self._stream(now, self._setpoint(), self._target_yaw)

    def _climbing(self, now):
        self.phase = 'climbing'

    def _setpoint(self):
        if self.phase == 'flying' and self._target_local is not None:
            return self._target_local
        return self._hold_local
