"""MavlinkVehicleLink: VehicleLink over MAVLink 2 with pymavlink (issue 12). The transport (udpin:, udpout:,
serial device) is pymavlink's mavutil connection; framing, checksums and message packing are pymavlink's; the
receive path is ReceiveFilter. Mode names and their encoding per autopilot follow PX4's px4_custom_mode.h and
ArduPilot Copter's mode numbers (docs/field.md, message table)."""
from swarm_coverage_field.mavlink import MAV_RESULT_NAMES, mavlink2, mavutil, new_parser
from swarm_coverage_field.receive_filter import ReceiveFilter
from swarm_coverage_field.vehicle_link import CommandAck, VehicleLink

# PX4 custom_mode: main mode in bits 16-23, sub mode in bits 24-31.
PX4_MODES = {'MANUAL': (1, 0), 'ALTCTL': (2, 0), 'POSCTL': (3, 0), 'AUTO.READY': (4, 1), 'AUTO.TAKEOFF': (4, 2),
             'AUTO.LOITER': (4, 3), 'AUTO.MISSION': (4, 4), 'AUTO.RTL': (4, 5), 'AUTO.LAND': (4, 6),
             'ACRO': (5, 0), 'OFFBOARD': (6, 0), 'STABILIZED': (7, 0)}
ARDUPILOT_MODES = {'STABILIZE': 0, 'ACRO': 1, 'ALT_HOLD': 2, 'AUTO': 3, 'GUIDED': 4, 'LOITER': 5, 'RTL': 6,
                   'LAND': 9, 'BRAKE': 17}
# The bridge's commands by autopilot: the mode that each generic action selects.
ACTION_MODES = {'px4': {'offboard': 'OFFBOARD', 'land': 'AUTO.LAND', 'rtl': 'AUTO.RTL', 'hold': 'AUTO.LOITER'},
                'ardupilot': {'offboard': 'GUIDED', 'land': 'LAND', 'rtl': 'RTL', 'hold': 'BRAKE'}}
STREAMED = {'LOCAL_POSITION_NED': mavlink2.MAVLINK_MSG_ID_LOCAL_POSITION_NED,
            'GLOBAL_POSITION_INT': mavlink2.MAVLINK_MSG_ID_GLOBAL_POSITION_INT,
            'SYS_STATUS': mavlink2.MAVLINK_MSG_ID_SYS_STATUS}
# SET_POSITION_TARGET_LOCAL_NED type mask: use position and yaw; ignore velocity, acceleration, yaw rate.
POSITION_YAW_MASK = (mavlink2.POSITION_TARGET_TYPEMASK_VX_IGNORE | mavlink2.POSITION_TARGET_TYPEMASK_VY_IGNORE |
                     mavlink2.POSITION_TARGET_TYPEMASK_VZ_IGNORE | mavlink2.POSITION_TARGET_TYPEMASK_AX_IGNORE |
                     mavlink2.POSITION_TARGET_TYPEMASK_AY_IGNORE | mavlink2.POSITION_TARGET_TYPEMASK_AZ_IGNORE |
                     mavlink2.POSITION_TARGET_TYPEMASK_YAW_RATE_IGNORE)


def px4_custom_mode(name):
    main, sub = PX4_MODES[name]
    return (main << 16) | (sub << 24)


def decode_mode(autopilot, custom_mode):
    """The mode name of a HEARTBEAT's custom_mode for `autopilot` ('px4' or 'ardupilot')."""
    if autopilot == 'px4':
        main, sub = (custom_mode >> 16) & 0xFF, (custom_mode >> 24) & 0xFF
        for name, code in PX4_MODES.items():
            if code == (main, sub) or (code[1] == 0 and code[0] == main and main != 4):
                return name
        return 'PX4(%d,%d)' % (main, sub)
    for name, number in ARDUPILOT_MODES.items():
        if number == custom_mode:
            return name
    return 'ARDUPILOT(%d)' % custom_mode


def mode_command_params(autopilot, mode):
    """MAV_CMD_DO_SET_MODE params 1-3 selecting `mode`."""
    flag = mavlink2.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED
    if autopilot == 'px4':
        main, sub = PX4_MODES[mode]
        return [flag, main, sub]
    return [flag, ARDUPILOT_MODES[mode], 0]


class _Sink(object):
    """pymavlink's framer writes here; the bytes go out through the transport."""

    def __init__(self, connection):
        self.connection = connection

    def write(self, data):
        self.connection.write(data)


class MavlinkVehicleLink(VehicleLink):
    """One vehicle at `url` (mavutil: 'udpin:127.0.0.1:14601', 'udpout:...', '/dev/ttyUSB0' with `baud`), system id
    `sysid`, autopilot 'px4' or 'ardupilot'. The bridge speaks as (own_sysid, own_compid)."""

    def __init__(self, url, sysid, autopilot, own_sysid=255, own_compid=190, baud=57600, connection=None):
        VehicleLink.__init__(self)
        self.sysid = sysid
        self.autopilot = autopilot
        self.connection = connection or mavutil.mavlink_connection(url, baud=baud, source_system=own_sysid,
                                                                   source_component=own_compid)
        self.mav = new_parser(own_sysid, own_compid, _Sink(self.connection))
        self.filter = ReceiveFilter(sysid, own_sysid)
        self.sent = 0

    # --- receive ---
    def poll(self, now):
        accepted = 0
        for _ in range(1000):  # bounded: a flood cannot starve the bridge's timer
            try:
                datagram = self.connection.recv(65535)
            except Exception:  # noqa: B902 - a transport error is a datagram lost, not a crash
                break
            if not datagram:
                break
            for message in self.filter.accept(datagram, now):
                self._handle(message, now)
                accepted += 1
        return accepted

    def feed(self, datagram, now):
        """One datagram straight into the receive path (tests, fuzzing)."""
        for message in self.filter.accept(datagram, now):
            self._handle(message, now)

    def _handle(self, message, now):
        kind = message.get_type()
        t = self.telemetry
        if kind == 'HEARTBEAT':
            if message.get_srcComponent() != mavlink2.MAV_COMP_ID_AUTOPILOT1 or \
                    message.autopilot == mavlink2.MAV_AUTOPILOT_INVALID:
                return  # a camera, a gimbal, another GCS on the vehicle's system id
            t.last_heartbeat = now
            t.armed = bool(message.base_mode & mavlink2.MAV_MODE_FLAG_SAFETY_ARMED)
            t.mode = decode_mode(self.autopilot, message.custom_mode)
        elif kind == 'LOCAL_POSITION_NED':
            t.position_ned = (message.x, message.y, message.z)
            t.velocity_ned = (message.vx, message.vy, message.vz)
            t.position_time = now
        elif kind == 'GLOBAL_POSITION_INT':
            t.global_position = (message.lat * 1e-7, message.lon * 1e-7, message.alt * 1e-3)
        elif kind == 'SYS_STATUS':
            t.battery_voltage = message.voltage_battery * 1e-3 if message.voltage_battery != 65535 else float('nan')
            t.battery_remaining = message.battery_remaining
        elif kind == 'STATUSTEXT':
            text = message.text.decode('utf-8', 'replace') if isinstance(message.text, bytes) else message.text
            t.status_texts.append((now, message.severity, text))
        elif kind == 'COMMAND_ACK':
            self.acks.append(CommandAck(message.command, message.result,
                                        MAV_RESULT_NAMES.get(message.result, 'MAV_RESULT(%d)' % message.result), now))

    # --- send ---
    def _send(self, message):
        try:
            self.mav.send(message)
            self.sent += 1
        except Exception:  # noqa: B902 - a full socket buffer or an unplugged radio: the datagram is lost
            pass

    def send_heartbeat(self):
        self._send(mavlink2.MAVLink_heartbeat_message(mavlink2.MAV_TYPE_GCS, mavlink2.MAV_AUTOPILOT_INVALID, 0, 0,
                                                      mavlink2.MAV_STATE_ACTIVE, 3))

    def _command_long(self, command, params):
        p = list(params) + [0.0] * (7 - len(params))
        self._send(mavlink2.MAVLink_command_long_message(self.sysid, mavlink2.MAV_COMP_ID_AUTOPILOT1, command, 0,
                                                         *[float(v) for v in p]))

    def request_telemetry(self, rates_hz):
        for name, rate in rates_hz.items():
            self._command_long(mavlink2.MAV_CMD_SET_MESSAGE_INTERVAL, [STREAMED[name], 1e6 / rate])

    def send_position_target(self, ned, yaw_ned):
        self._send(mavlink2.MAVLink_set_position_target_local_ned_message(
            0, self.sysid, mavlink2.MAV_COMP_ID_AUTOPILOT1, mavlink2.MAV_FRAME_LOCAL_NED, POSITION_YAW_MASK,
            ned[0], ned[1], ned[2], 0, 0, 0, 0, 0, 0, yaw_ned, 0))

    def send_command(self, name, params=()):
        if name in ('arm', 'disarm'):
            command = mavlink2.MAV_CMD_COMPONENT_ARM_DISARM
            self._command_long(command, [1.0 if name == 'arm' else 0.0])
        elif name in ACTION_MODES[self.autopilot]:
            command = mavlink2.MAV_CMD_DO_SET_MODE
            self._command_long(command, mode_command_params(self.autopilot, ACTION_MODES[self.autopilot][name]))
        elif name == 'takeoff':
            command = mavlink2.MAV_CMD_NAV_TAKEOFF
            self._command_long(command, [0, 0, 0, float('nan'), float('nan'), float('nan'), params[0]])
        else:
            raise ValueError('unknown vehicle command %r' % name)
        return command

    def link_figures(self):
        figures = self.filter.figures()
        figures['sent'] = self.sent
        return figures

    def close(self):
        try:
            self.connection.close()
        except Exception:  # noqa: B902
            pass
