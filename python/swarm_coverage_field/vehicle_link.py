"""VehicleLink: the one interface between the field bridge and a vehicle (issue 12). MAVLink 2 is its first
implementation (mavlink_link.MavlinkVehicleLink). Another transport plugs in here: an ETHNOS link (thesis ch. 6,
the AscTec vehicles' framework) would subclass VehicleLink, translate its telemetry into Telemetry and its
command answers into CommandAck, and be picked by the fleet entry's URL scheme in fleet.make_link()."""
import abc
import collections


class Telemetry(object):
    """What the vehicle last told the bridge. Times are the bridge's clock [s]; positions LOCAL_NED [m]."""

    def __init__(self):
        self.last_heartbeat = None   # time of the last heartbeat, None before the first
        self.armed = False
        self.mode = 'UNKNOWN'        # decoded autopilot mode: OFFBOARD, GUIDED, AUTO.LAND, ...
        self.position_ned = None     # (n, e, d) [m] or None
        self.position_time = None
        self.velocity_ned = (0.0, 0.0, 0.0)
        self.battery_voltage = float('nan')  # [V]
        self.battery_remaining = -1  # [%], -1 unknown
        self.global_position = None  # (lat [deg], lon [deg], alt [m]) or None
        self.status_texts = collections.deque(maxlen=20)  # (time, severity, text)

    def heartbeat_age(self, now):
        """Seconds since the last heartbeat [s], None before the first."""
        return None if self.last_heartbeat is None else now - self.last_heartbeat


class CommandAck(object):
    """A COMMAND_ACK: `command` (MAV_CMD id), `result` (MAV_RESULT value) and its name."""

    def __init__(self, command, result, result_name, time):
        self.command = command
        self.result = result
        self.result_name = result_name
        self.time = time

    @property
    def accepted(self):
        return self.result == 0  # MAV_RESULT_ACCEPTED


class VehicleLink(abc.ABC):
    """Commands and telemetry of one vehicle. Nothing blocks: poll() reads what has arrived."""

    def __init__(self):
        self.telemetry = Telemetry()
        self.acks = collections.deque(maxlen=50)

    @abc.abstractmethod
    def poll(self, now):
        """Reads every pending datagram, updating telemetry and acks. Returns the number of accepted messages."""

    @abc.abstractmethod
    def send_heartbeat(self):
        """The bridge's own 1 Hz heartbeat."""

    @abc.abstractmethod
    def request_telemetry(self, rates_hz):
        """Asks the vehicle to stream messages at rates: {message name: Hz}."""

    @abc.abstractmethod
    def send_position_target(self, ned, yaw_ned):
        """One position + yaw setpoint, LOCAL_NED [m], yaw [rad from north, clockwise]."""

    @abc.abstractmethod
    def send_command(self, name, params):
        """A command by name (arm, disarm, mode, takeoff, land, rtl, hold) with its numeric params; returns the
        MAV_CMD-like id whose CommandAck answers it."""

    @abc.abstractmethod
    def link_figures(self):
        """Receive-path counters: {'datagrams':, 'accepted':, 'gaps':, 'dropped': {cause: n}}."""

    def close(self):
        """Releases the transport."""

    def pop_ack(self, command):
        """The oldest CommandAck for `command`, removed; None if none arrived."""
        for ack in list(self.acks):
            if ack.command == command:
                self.acks.remove(ack)
                return ack
        return None

    def last_status_text(self, since=None):
        """The last STATUSTEXT (after time `since` when given), or ''."""
        for time, _, text in reversed(self.telemetry.status_texts):
            if since is None or time >= since:
                return text
        return ''
