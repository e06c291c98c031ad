"""A MAVLink 2 vehicle emulator with PX4 offboard semantics (issue 12, docs/field.md "Emulator"), so the whole
field chain runs on loopback. It flies the project's own multirotor model (src/sim, through the ROS-free
`field_vehicle_model` executable: emulated_airframe.h) and injects link faults (link_faults.py).

Semantics (PX4 v1.14 as documented for offboard control):
- HEARTBEAT at 1 Hz (MAV_TYPE_QUADROTOR, MAV_AUTOPILOT_PX4, custom_mode in px4_custom_mode encoding);
  LOCAL_POSITION_NED, GLOBAL_POSITION_INT and SYS_STATUS streamed (rates changeable by SET_MESSAGE_INTERVAL).
- Every COMMAND_LONG addressed to it is answered with a COMMAND_ACK: arming (refused with a STATUSTEXT when the
  emulator is told to refuse), DO_SET_MODE, NAV_LAND, NAV_RETURN_TO_LAUNCH, NAV_TAKEOFF, SET_MESSAGE_INTERVAL.
- OFFBOARD is refused (MAV_RESULT_DENIED + STATUSTEXT) until SET_POSITION_TARGET_LOCAL_NED has streamed for 1 s.
- In OFFBOARD, a setpoint stream silent for COM_OF_LOSS_T = 1 s switches to AUTO.LAND (COM_OBL_RC_ACT = Land).
- AUTO.LAND descends at 0.7 m/s (MPC_LAND_SPEED) and disarms 1 s after touching down (COM_DISARM_LAND).

With autopilot 'ardupilot' it answers as ArduPilot Copter instead: MAV_AUTOPILOT_ARDUPILOTMEGA and Copter mode
numbers (STABILIZE, GUIDED, LAND, RTL, BRAKE); nothing is streamed until SET_MESSAGE_INTERVAL asks; in GUIDED the
vehicle waits on the ground for NAV_TAKEOFF, then follows position targets and holds the last one when they stop;
a GCS heartbeat (system 255, SYSID_MYGCS) silent for FS_GCS_TIMEOUT = 5 s makes it LAND (FS_GCS_ENABLE = 5).
The modes are kept under PX4 names inside (GUIDED is 'OFFBOARD', LAND 'AUTO.LAND', ...).
"""
import json
import math
import os
import subprocess
import tempfile

from swarm_coverage_field.coordinates import enu_to_ned, geodetic_of, ned_to_enu, ned_yaw_to_enu
from swarm_coverage_field.link_faults import FaultyChannel
from swarm_coverage_field.mavlink import mavlink2, new_parser
from swarm_coverage_field.mavlink_link import ARDUPILOT_MODES, PX4_MODES, px4_custom_mode

COM_OF_LOSS_T = 1.0      # [s] offboard setpoint loss time
FS_GCS_TIMEOUT = 5.0     # [s] ArduPilot GCS failsafe
# ArduPilot Copter mode <-> the emulator's internal (PX4) mode names
ARDUPILOT_INTERNAL = {'STABILIZE': 'POSCTL', 'GUIDED': 'OFFBOARD', 'LAND': 'AUTO.LAND', 'RTL': 'AUTO.RTL',
                      'BRAKE': 'AUTO.LOITER', 'LOITER': 'AUTO.LOITER'}
OFFBOARD_STREAM_T = 1.0  # [s] setpoints needed before OFFBOARD is accepted
LAND_SPEED = 0.7         # [m/s]
DISARM_AFTER_LAND = 1.0  # [s]
RESULT = {'accepted': mavlink2.MAV_RESULT_ACCEPTED, 'denied': mavlink2.MAV_RESULT_DENIED,
          'unsupported': mavlink2.MAV_RESULT_UNSUPPORTED, 'failed': mavlink2.MAV_RESULT_FAILED}


class AirframeProcess(object):
    """The multirotor model in a child process (field_vehicle_model): step(dt, target ENU, yaw) -> state."""

    def __init__(self, executable, physics_hz=500.0):
        self.process = subprocess.Popen([executable, '--physics-hz', str(physics_hz)], stdin=subprocess.PIPE,
                                        stdout=subprocess.PIPE, universal_newlines=True, bufsize=1)
        self.state = {'t': 0.0, 'position': (0.0, 0.0, 0.0), 'velocity': (0.0, 0.0, 0.0), 'yaw': 0.0,
                      'crashed': False}

    def step(self, dt, target_enu, yaw):
        self.process.stdin.write('step %.6f %.6f %.6f %.6f %.6f\n' % ((dt,) + tuple(target_enu) + (yaw,)))
        self.process.stdin.flush()
        reply = self.process.stdout.readline().split()
        if not reply or reply[0] != 'state' or len(reply) != 12:
            raise RuntimeError('field_vehicle_model answered %r' % ' '.join(reply))
        v = [float(x) for x in reply[1:11]]
        self.state = {'t': v[0], 'position': tuple(v[1:4]), 'velocity': tuple(v[4:7]), 'yaw': v[9],
                      'crashed': reply[11] == '1'}
        return self.state

    def close(self):
        if self.process.poll() is None:
            self.process.stdin.close()
            self.process.wait(timeout=5)


class _OutSink(object):
    def __init__(self, emulator):
        self.emulator = emulator

    def write(self, data):
        self.emulator.outgoing.offer(bytes(data), self.emulator.now)


class Px4Emulator(object):
    """One emulated PX4 vehicle with system id `sysid` on transport `connection` (a mavutil connection)."""

    def __init__(self, sysid, connection, airframe, faults, home=(44.4056, 8.9463, 10.0), refuse_arming='',
                 summary_path='', start_time=0.0, autopilot='px4'):
        if autopilot not in ('px4', 'ardupilot'):
            raise ValueError('autopilot must be px4 or ardupilot, not %r' % autopilot)
        self.autopilot = autopilot
        self.sysid = sysid
        self.connection = connection
        self.airframe = airframe
        self.home = home
        self.refuse_arming = refuse_arming
        self.summary_path = summary_path
        self.now = start_time
        self.start = start_time
        self.outgoing = FaultyChannel(faults, 1)
        self.incoming = FaultyChannel(faults, 2)
        self.mav = new_parser(sysid, mavlink2.MAV_COMP_ID_AUTOPILOT1, _OutSink(self))
        self.parser = new_parser()
        self.armed = False
        self.mode = 'POSCTL'
        self.events = []
        self.rates = {'LOCAL_POSITION_NED': 20.0, 'GLOBAL_POSITION_INT': 5.0, 'SYS_STATUS': 2.0, 'HEARTBEAT': 1.0}
        if autopilot == 'ardupilot':  # ArduPilot streams nothing until asked
            self.rates.update({'LOCAL_POSITION_NED': 0.0, 'GLOBAL_POSITION_INT': 0.0, 'SYS_STATUS': 0.0})
        self.last_gcs_heartbeat = None
        self.guided_takeoff = False   # ArduPilot: NAV_TAKEOFF given in GUIDED
        self._last_sent = {}
        self.setpoint = None          # (n, e, d, yaw)
        self.last_setpoint = None
        self.stream_since = None
        self.hold = (0.0, 0.0, 0.0)   # ENU target outside offboard
        self.land_z = None
        self.touchdown = None
        self.takeoff_alt = None
        self.max_height = 0.0
        self.ignored = 0
        self.write_summary()

    # --- bookkeeping ---
    def event(self, text, **extra):
        entry = {'t': round(self.now - self.start, 3), 'event': text}
        entry.update(extra)
        self.events.append(entry)
        self.write_summary()

    def summary(self):
        s = self.airframe.state
        return {'sysid': self.sysid, 'autopilot': self.autopilot, 'armed': self.armed, 'mode': self.mode_name(), 'position_enu': list(s['position']),
                'crashed': s['crashed'], 'max_height': round(self.max_height, 3),
                'landed_by_failsafe': any(e['event'] == 'failsafe' for e in self.events) and
                any(e['event'] == 'landed' for e in self.events),
                'events': self.events, 'link': {'out': self.outgoing.counts, 'in': self.incoming.counts},
                'ignored_frames': self.ignored}

    def write_summary(self):
        if not self.summary_path:
            return
        folder = os.path.dirname(os.path.abspath(self.summary_path))
        fd, tmp = tempfile.mkstemp(prefix='.emulator_', dir=folder)
        with os.fdopen(fd, 'w') as f:
            json.dump(self.summary(), f, indent=1)
        os.replace(tmp, self.summary_path)

    def status(self, severity, text):
        self.mav.send(mavlink2.MAVLink_statustext_message(severity, text.encode('utf-8')[:50]))

    def ack(self, command, result):
        self.mav.send(mavlink2.MAVLink_command_ack_message(command, result, 0, 0, 255, 190))

    # --- receive ---
    def receive(self):
        for _ in range(500):
            try:
                datagram = self.connection.recv(65535)
            except Exception:  # noqa: B902
                break
            if not datagram:
                break
            self.incoming.offer(bytes(datagram), self.now)
        for datagram in self.incoming.due(self.now):
            try:
                self.parser.buf, self.parser.buf_index, self.parser.expected_length = bytearray(), 0, 12
                message = self.parser.parse_char(bytearray(datagram))
                while message is not None:
                    self.handle(message)
                    message = self.parser.parse_char(b'')
            except Exception:  # noqa: B902 - a broken datagram is ignored, as an autopilot does
                self.ignored += 1

    def handle(self, message):
        kind = message.get_type()
        if kind == 'BAD_DATA' or getattr(message, 'target_system', self.sysid) not in (self.sysid, 0):
            self.ignored += 1
            return
        if kind == 'HEARTBEAT' and message.type == mavlink2.MAV_TYPE_GCS and message.get_srcSystem() == 255:
            self.last_gcs_heartbeat = self.now
        elif kind == 'SET_POSITION_TARGET_LOCAL_NED':
            if message.coordinate_frame != mavlink2.MAV_FRAME_LOCAL_NED:
                self.ignored += 1
                return
            if self.last_setpoint is None or self.now - self.last_setpoint > 0.5:
                self.stream_since = self.now
            self.last_setpoint = self.now
            self.setpoint = (message.x, message.y, message.z, message.yaw)
        elif kind == 'COMMAND_LONG':
            self.command(message)

    def command(self, m):
        c = m.command
        if c == mavlink2.MAV_CMD_COMPONENT_ARM_DISARM:
            if m.param1 >= 0.5:
                if self.refuse_arming:
                    self.status(mavlink2.MAV_SEVERITY_CRITICAL, 'Arming denied: ' + self.refuse_arming)
                    self.ack(c, RESULT['denied'])
                    self.event('arming refused', reason=self.refuse_arming)
                    return
                if not self.armed:
                    self.armed = True
                    self.hold = self.airframe.state['position']
                    for channel in (self.outgoing, self.incoming):
                        if channel.cut_origin is None:
                            channel.cut_origin = self.now
                    self.event('armed')
                self.ack(c, RESULT['accepted'])
            else:
                if self.armed and self.airframe.state['position'][2] > 0.3:
                    self.status(mavlink2.MAV_SEVERITY_WARNING, 'Disarming denied: not landed')
                    self.ack(c, RESULT['denied'])
                    return
                self.disarm('commanded')
                self.ack(c, RESULT['accepted'])
        elif c == mavlink2.MAV_CMD_DO_SET_MODE:
            main, sub = int(round(m.param2)), int(round(m.param3))
            if self.autopilot == 'ardupilot':
                names = [ARDUPILOT_INTERNAL[n] for n, number in ARDUPILOT_MODES.items()
                         if number == main and n in ARDUPILOT_INTERNAL]
            else:
                names = [n for n, code in PX4_MODES.items() if code == (main, sub)]
            if not names:
                self.ack(c, RESULT['unsupported'])
                return
            name = names[0]
            if self.autopilot == 'px4' and name == 'OFFBOARD' and not self.streaming_for(OFFBOARD_STREAM_T):
                self.status(mavlink2.MAV_SEVERITY_CRITICAL, 'Switching to Offboard rejected: no setpoints')
                self.ack(c, RESULT['denied'])
                self.event('offboard refused')
                return
            self.set_mode(name)
            self.ack(c, RESULT['accepted'])
        elif c == mavlink2.MAV_CMD_NAV_LAND:
            self.set_mode('AUTO.LAND')
            self.ack(c, RESULT['accepted'])
        elif c == mavlink2.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            self.set_mode('AUTO.RTL')
            self.ack(c, RESULT['accepted'])
        elif c == mavlink2.MAV_CMD_NAV_TAKEOFF:
            if not self.armed:
                self.ack(c, RESULT['denied'])
                return
            self.takeoff_alt = m.param7 if math.isfinite(m.param7) else 2.5
            if self.autopilot == 'ardupilot':
                if self.mode != 'OFFBOARD':
                    self.status(mavlink2.MAV_SEVERITY_WARNING, 'Takeoff: not in GUIDED')
                    self.ack(c, RESULT['denied'])
                    return
                self.guided_takeoff = True
                self.setpoint = None  # climb first; targets sent from now on take over
                self.event('takeoff', altitude=self.takeoff_alt)
            else:
                self.set_mode('AUTO.TAKEOFF')
            self.ack(c, RESULT['accepted'])
        elif c == mavlink2.MAV_CMD_SET_MESSAGE_INTERVAL:
            names = {mavlink2.MAVLINK_MSG_ID_LOCAL_POSITION_NED: 'LOCAL_POSITION_NED',
                     mavlink2.MAVLINK_MSG_ID_GLOBAL_POSITION_INT: 'GLOBAL_POSITION_INT',
                     mavlink2.MAVLINK_MSG_ID_SYS_STATUS: 'SYS_STATUS'}
            name = names.get(int(round(m.param1)))
            if name is None or not m.param2 > 0:
                self.ack(c, RESULT['unsupported'])
                return
            self.rates[name] = min(50.0, 1e6 / m.param2)
            self.ack(c, RESULT['accepted'])
        else:
            self.ack(c, RESULT['unsupported'])

    def streaming_for(self, seconds):
        return (self.last_setpoint is not None and self.now - self.last_setpoint <= 0.5 and
                self.now - self.stream_since >= seconds)

    def mode_name(self):
        """The current mode as this autopilot calls it."""
        if self.autopilot == 'ardupilot':
            for name, internal in ARDUPILOT_INTERNAL.items():
                if internal == self.mode:
                    return name
        return self.mode

    def custom_mode(self):
        if self.autopilot == 'ardupilot':
            return ARDUPILOT_MODES[self.mode_name()]
        return px4_custom_mode(self.mode)

    def set_mode(self, name):
        if name == self.mode:
            return
        self.mode = name
        p = self.airframe.state['position']
        if name == 'AUTO.LAND':
            self.land_z = p[2]
            self.hold = (p[0], p[1], p[2])
        elif name in ('AUTO.LOITER', 'POSCTL'):
            self.hold = p
        self.event('mode', mode=self.mode_name())

    def disarm(self, why):
        if self.armed:
            self.armed = False
            self.event('disarmed', reason=why)

    # --- flight ---
    def target(self, dt):
        """The ENU target and yaw the autopilot flies to now."""
        p = self.airframe.state['position']
        yaw = self.airframe.state['yaw']
        if self.autopilot == 'ardupilot' and self.armed and self.mode != 'AUTO.LAND' and \
                self.last_gcs_heartbeat is not None and self.now - self.last_gcs_heartbeat > FS_GCS_TIMEOUT:
            self.status(mavlink2.MAV_SEVERITY_CRITICAL, 'GCS Failsafe')
            self.event('failsafe', cause='no GCS heartbeat for %.1f s (FS_GCS_TIMEOUT)' % FS_GCS_TIMEOUT,
                       action='land')
            self.set_mode('AUTO.LAND')
        if self.autopilot == 'ardupilot' and self.mode == 'OFFBOARD' and self.armed:
            if self.setpoint is not None and self.guided_takeoff:
                n, e, d, yaw_ned = self.setpoint
                return ned_to_enu(n, e, d), ned_yaw_to_enu(yaw_ned)  # held when targets stop
            if self.guided_takeoff:
                return (self.hold[0], self.hold[1], self.takeoff_alt), yaw
            return self.hold, yaw  # on the ground until NAV_TAKEOFF
        if self.mode == 'OFFBOARD' and self.armed:
            if self.last_setpoint is None or self.now - self.last_setpoint > COM_OF_LOSS_T:
                self.status(mavlink2.MAV_SEVERITY_CRITICAL, 'Failsafe: offboard signal lost, landing')
                self.event('failsafe', cause='offboard setpoints lost for %.1f s (COM_OF_LOSS_T)' % COM_OF_LOSS_T,
                           action='land')
                self.set_mode('AUTO.LAND')
            else:
                n, e, d, yaw_ned = self.setpoint
                return ned_to_enu(n, e, d), ned_yaw_to_enu(yaw_ned)
        if self.mode == 'AUTO.RTL':
            if math.hypot(p[0], p[1]) < 0.3:
                self.set_mode('AUTO.LAND')
            else:
                return (0.0, 0.0, max(p[2], 2.0)), yaw
        if self.mode == 'AUTO.TAKEOFF':
            if abs(p[2] - self.takeoff_alt) < 0.2:
                self.set_mode('AUTO.LOITER')
            return (self.hold[0], self.hold[1], self.takeoff_alt), yaw
        if self.mode == 'AUTO.LAND':
            self.land_z = max(-0.3, self.land_z - LAND_SPEED * dt)
            return (self.hold[0], self.hold[1], self.land_z), yaw
        return self.hold, yaw

    def tick(self, now):
        dt = max(0.0, min(0.2, now - self.now))
        self.now = now
        self.receive()
        if self.armed:
            target, yaw = self.target(dt)
            state = self.airframe.step(dt, target, yaw)
            self.max_height = max(self.max_height, state['position'][2])
            if state['crashed'] and not any(e['event'] == 'crashed' for e in self.events):
                self.event('crashed')
                self.disarm('crash')
            on_ground = state['position'][2] < 0.15 and abs(state['velocity'][2]) < 0.3
            if self.mode == 'AUTO.LAND' and on_ground and self.land_z <= 0.0:
                if self.touchdown is None:
                    self.touchdown = now
                    self.event('landed')
                elif now - self.touchdown >= DISARM_AFTER_LAND:
                    self.disarm('landed (COM_DISARM_LAND)')
            else:
                self.touchdown = None
        self.send_telemetry()
        for datagram in self.outgoing.due(now):
            try:
                self.connection.write(datagram)
            except Exception:  # noqa: B902 - the bridge is not listening (yet)
                pass

    def due(self, name):
        if self.rates[name] <= 0.0:
            return False
        period = 1.0 / self.rates[name]
        last = self._last_sent.get(name)
        if last is None or self.now >= last + period - 1e-6:
            # due times on a fixed grid: the mean rate is the requested one whatever the loop's rate
            self._last_sent[name] = last + period if last is not None and self.now - last < 2 * period else self.now
            return True
        return False

    def send_telemetry(self):
        boot_ms = int((self.now - self.start) * 1000) & 0xFFFFFFFF
        s = self.airframe.state
        if self.due('HEARTBEAT'):
            base = mavlink2.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | (mavlink2.MAV_MODE_FLAG_SAFETY_ARMED if self.armed
                                                                 else 0)
            state = mavlink2.MAV_STATE_ACTIVE if self.armed else mavlink2.MAV_STATE_STANDBY
            autopilot = mavlink2.MAV_AUTOPILOT_ARDUPILOTMEGA if self.autopilot == 'ardupilot' else \
                mavlink2.MAV_AUTOPILOT_PX4
            self.mav.send(mavlink2.MAVLink_heartbeat_message(mavlink2.MAV_TYPE_QUADROTOR, autopilot,
                                                             base, self.custom_mode(), state, 3))
        if self.due('LOCAL_POSITION_NED'):
            n, e, d = enu_to_ned(*s['position'])
            vn, ve, vd = enu_to_ned(*s['velocity'])
            self.mav.send(mavlink2.MAVLink_local_position_ned_message(boot_ms, n, e, d, vn, ve, vd))
        if self.due('GLOBAL_POSITION_INT'):
            lat, lon, alt = geodetic_of(s['position'], self.home)
            vn, ve, vd = enu_to_ned(*s['velocity'])
            heading = int(math.degrees(math.pi / 2 - s['yaw']) % 360 * 100)
            self.mav.send(mavlink2.MAVLink_global_position_int_message(
                boot_ms, int(lat * 1e7), int(lon * 1e7), int(alt * 1000), int(s['position'][2] * 1000),
                int(vn * 100), int(ve * 100), int(vd * 100), heading))
        if self.due('SYS_STATUS'):
            minutes = (self.now - self.start) / 60.0
            remaining = max(0, int(100 - 2 * minutes))
            voltage = int((16.8 - 0.02 * minutes) * 1000)
            self.mav.send(mavlink2.MAVLink_sys_status_message(0, 0, 0, 500, voltage, -1, remaining, 0, 0, 0, 0,
                                                              0, 0))
