"""What the ground-station console knows about a run (issue 14), without ROS.

The ROS node (scripts/ground_station) feeds it from its callbacks; the web server (console_server.py) reads
snapshots of it. Every method takes one short lock and never blocks on the network, so a slow or vanished
web client can never hold up a ROS callback (the server polls `version`, nothing here calls into it).

Units: positions [m] in the map frame, times [s]. Wall times come from `clock` (time.monotonic by default).
"""

import math
import threading
import time

# Mission commands the console offers (srv/MissionCommand.srv); replan_without takes a drone id.
COMMANDS = ('start', 'hold', 'resume', 'return', 'land', 'replan_without')

# A drone counts as still when it moved less than STILL_DISTANCE [m] during the last STILL_WINDOW [s wall].
STILL_DISTANCE = 0.05
STILL_WINDOW = 1.0
# ... and as moving again after MOVED_DISTANCE [m] from where it was when a resume/start was sent.
MOVED_DISTANCE = 0.2
# Heights below LANDED_HEIGHT [m] count as on the ground (landed after `land`, crashed otherwise).
LANDED_HEIGHT = 0.3
# A return counts as done within HOME_DISTANCE [m] of the start (the trail's first point).
HOME_DISTANCE = 0.3
# A pose silent for LOST_AFTER [s wall] makes the drone "lost" (the field bridge's link state wins when given).
LOST_AFTER = 10.0
# A command not confirmed within CONFIRM_TIMEOUT [s wall] is shown as "unconfirmed".
CONFIRM_TIMEOUT = 180.0
MAX_EVENTS = 300
POSE_HISTORY_S = 5.0


def vehicle_state_fields(msg):
    """The console's view of a field bridge's quad_<i>/state message (swarm_coverage/FieldVehicleState: link
    LINK_CONNECTING 0 / LINK_UP 1 / LINK_LOST 2 / LINK_RECOVERED 3, in_plan, armed, mode, battery_remaining [%]
    (-1 unknown), battery_voltage [V] (NaN unknown)), read by attribute so that any message with those fields
    works: a dict of link ('connecting', 'up', 'lost', 'recovered'), in_plan, armed, mode, battery (fraction
    0..1 or None), voltage ([V] or None)."""
    link = getattr(msg, 'link', None)
    names = {0: 'connecting', 1: 'up', 2: 'lost', 3: 'recovered'}
    remaining = getattr(msg, 'battery_remaining', None)
    battery = remaining / 100.0 if isinstance(remaining, (int, float)) and 0.0 <= remaining <= 100.0 else None
    voltage = getattr(msg, 'battery_voltage', None)
    if not isinstance(voltage, (int, float)) or math.isnan(voltage) or voltage <= 0.0:
        voltage = None
    mode = getattr(msg, 'mode', None)
    return {'link': names.get(link) if isinstance(link, int) else None, 'in_plan': getattr(msg, 'in_plan', None),
            'armed': getattr(msg, 'armed', None), 'mode': str(mode) if mode else None, 'battery': battery,
            'voltage': voltage}


class DroneState:
    """One drone as the page shows it."""

    def __init__(self, drone_id):
        self.id = drone_id
        self.position = None          # (x, y, z) [m]
        self.last_pose_wall = None    # clock() of the last pose
        self.max_height = 0.0         # [m], to tell a crash (was flying, now on the ground)
        self.distance = 0.0           # flown, along the received poses [m]
        self.history = []             # [(wall, x, y, z)] of the last POSE_HISTORY_S
        self.trail = []               # [(x, y)] from quad_<i>/trail
        self.link = None              # field bridge: 'up' / 'lost' (None: no quad_<i>/state)
        self.armed = None
        self.mode = None
        self.battery = None           # fraction 0..1 where a source gives it
        self.voltage = None           # [V] where a source gives it
        self.in_plan = None           # field bridge: False once out of the plan
        self.left_out = False         # replan_without
        self.completed = False        # offline: pathCompleted COMPLETED of the current plan


class ConsoleState:
    """Thread-safe run state for the console: map, counts, drones, coverage, events, commands, report."""

    def __init__(self, robots, clock=time.monotonic):
        if robots < 1:
            raise ValueError('robots must be at least 1, not %r' % robots)
        self._lock = threading.Lock()
        self._clock = clock
        self._start_wall = clock()
        self.robots = robots
        self.version = 0              # increased by every change; the server sends when it moved
        self.grid_version = 0
        self._grid = None             # dict: width, height, resolution, origin, cells (-1 blocked, 0..100)
        self._drones = [DroneState(i) for i in range(robots)]
        self._coverage = 0.0
        self._coverage_complete_logged = False
        self._sim_elapsed = 0.0
        self._events = []
        self._event_seq = 0
        self._commands = []
        self._plan_id = 0
        self._held = False
        self._aborted = None          # 'return' / 'land'
        self._report = None           # dict: ended_by, complete, files [{name, size}]
        self._shown_status = [None] * robots  # for the log of status changes
        self._ended = False

    # ---- inputs (ROS callbacks) -------------------------------------------------------------------------
    def set_grid(self, width, height, resolution, origin_x, origin_y, cells):
        """count_map (nav_msgs/OccupancyGrid): row 0 is the bottom row; -1 blocked, 0..100 visits scaled."""
        if width * height != len(cells):
            raise ValueError('grid of %dx%d with %d cells' % (width, height, len(cells)))
        with self._lock:
            self._grid = {'width': width, 'height': height, 'resolution': resolution,
                          'origin': [origin_x, origin_y], 'cells': list(cells)}
            self.grid_version += 1
            self.version += 1

    def set_coverage(self, fraction):
        with self._lock:
            self._coverage = float(fraction)
            if self._coverage >= 1.0 and not self._coverage_complete_logged:
                self._coverage_complete_logged = True
                self._log('coverage', 'coverage complete')
            self.version += 1

    def set_sim_elapsed(self, seconds):
        with self._lock:
            self._sim_elapsed = max(0.0, float(seconds))

    def set_pose(self, drone, x, y, z):
        with self._lock:
            d = self._drone(drone)
            now = self._clock()
            if d.position is not None:
                d.distance += math.sqrt((x - d.position[0]) ** 2 + (y - d.position[1]) ** 2 +
                                        (z - d.position[2]) ** 2)
            elif d.link is None and d.last_pose_wall is None:
                self._log('drone', 'drone %d: first pose' % drone)
            d.position = (x, y, z)
            d.max_height = max(d.max_height, z)
            d.last_pose_wall = now
            d.history.append((now, x, y, z))
            while d.history and d.history[0][0] < now - POSE_HISTORY_S:
                d.history.pop(0)
            self._check_commands()
            self.version += 1

    def set_trail(self, drone, points):
        with self._lock:
            self._drone(drone).trail = [(float(x), float(y)) for x, y in points]
            self.version += 1

    def set_vehicle_state(self, drone, link=None, armed=None, mode=None, battery=None, voltage=None, in_plan=None):
        """quad_<i>/state of the field bridge (vehicle_state_fields): link 'up'/'lost'/..., armed, flight mode,
        battery 0..1, voltage [V], in_plan."""
        with self._lock:
            d = self._drone(drone)
            if link is not None and link != d.link:
                if link == 'lost':
                    self._log('lost', 'drone %d: link lost' % drone)
                elif d.link == 'lost':
                    self._log('drone', 'drone %d: link %s' % (drone, link))
                d.link = link
            if in_plan is False and d.in_plan is not False:
                self._log('lost', 'drone %d: out of the plan (field bridge)' % drone)
            for name, value in (('armed', armed), ('mode', mode), ('battery', battery), ('voltage', voltage),
                                ('in_plan', in_plan)):
                if value is not None:
                    setattr(d, name, value)
            self.version += 1

    def on_ctrl_signal(self, command, robot, plan_id):
        """What the mission node sent on quadCtrlSignal (command name as msg/QuadCtrlSignal.msg, e.g. REPLAN)."""
        with self._lock:
            if command == 'REPLAN' and plan_id > self._plan_id:
                self._plan_id = plan_id
                for d in self._drones:
                    d.completed = False
                self._log('replan', 'new plan %d sent to the drones' % plan_id)
            elif command == 'START' and plan_id > self._plan_id:
                self._plan_id = plan_id
                self._log('plan', 'plan %d sent to the drones' % plan_id)
            elif command == 'STOP' and 0 <= robot < self.robots and not self._drones[robot].left_out:
                self._drones[robot].left_out = True
                self._log('lost', 'drone %d stopped by the mission node' % robot)
            self._check_commands()
            self.version += 1

    def on_path_completed(self, robot, plan_id, status):
        with self._lock:
            if 0 <= robot < self.robots and status == 'COMPLETED' and plan_id == self._plan_id:
                if not self._drones[robot].completed:
                    self._drones[robot].completed = True
                    self._log('drone', 'drone %d completed plan %d' % (robot, plan_id))
                self.version += 1

    def set_report(self, ended_by, complete, files):
        """The run's report appeared: files = [{'name', 'size'}] the server may serve."""
        with self._lock:
            self._report = {'ended_by': ended_by, 'complete': complete, 'files': list(files)}
            self._ended = True
            self._log('report', 'run over (%s, coverage %s); report ready' %
                      (ended_by, 'complete' if complete else 'incomplete'))
            self.version += 1

    def mark_ended(self, why):
        with self._lock:
            if not self._ended:
                self._ended = True
                self._log('report', why)
                self.version += 1

    @property
    def ended(self):
        with self._lock:
            return self._ended

    # ---- commands ------------------------------------------------------------------------------------------
    def command_sent(self, command, robot, accepted, message, plan_id=0):
        """Records a command and the mission node's answer; returns its id. Confirmation follows the poses."""
        with self._lock:
            entry = {'id': len(self._commands) + 1, 'command': command, 'robot': robot,
                     'state': 'sent' if accepted else 'refused', 'message': message,
                     'plan_id': plan_id, 'sent_wall': self._clock(),
                     'origin': {d.id: d.position for d in self._drones}}
            self._commands.append(entry)
            what = command if command != 'replan_without' else 'replan without drone %d' % robot
            if accepted:
                self._log('command', 'command sent: %s (%s)' % (what, message))
                if command == 'hold':
                    self._held = True
                elif command in ('resume', 'start'):
                    self._held = False
                elif command in ('return', 'land'):
                    self._aborted = command
                elif command == 'replan_without' and 0 <= robot < self.robots:
                    self._drones[robot].left_out = True
            else:
                self._log('command', 'command refused: %s (%s)' % (what, message))
            self._check_commands()
            self.version += 1
            return entry['id']

    def _active(self):
        return [d for d in self._drones if not d.left_out and d.position is not None and
                self._status(d) not in ('lost', 'crashed')]

    def _still(self, d, since):
        """True when d moved < STILL_DISTANCE over the last STILL_WINDOW s, all of it after `since`."""
        now = self._clock()
        if now - since < STILL_WINDOW or not d.history:
            return False
        window = [h for h in d.history if h[0] >= now - STILL_WINDOW]
        if not window:
            return True  # no pose for a while: nothing moves (a lost drone is excluded before)
        x0, y0, z0 = window[-1][1:]
        return all(math.sqrt((x - x0) ** 2 + (y - y0) ** 2 + (z - z0) ** 2) < STILL_DISTANCE
                   for _, x, y, z in window)

    def _confirmed(self, entry):
        command, drones = entry['command'], self._active()
        if command == 'hold':
            return bool(drones) and all(self._still(d, entry['sent_wall']) for d in drones)
        if command in ('resume', 'start'):
            for d in drones:
                origin = entry['origin'].get(d.id)
                if origin is not None and math.dist(origin, d.position) > MOVED_DISTANCE:
                    return True
            return False
        if command == 'land':
            return bool(drones) and all(d.position[2] < LANDED_HEIGHT for d in drones)
        if command == 'return':
            return bool(drones) and all(
                d.trail and math.dist(d.trail[0], d.position[:2]) < HOME_DISTANCE and
                self._still(d, entry['sent_wall']) for d in drones)
        if command == 'replan_without':
            if entry['plan_id']:  # offline: the survivors' new plan arrived on quadCtrlSignal
                return self._plan_id >= entry['plan_id']
            robot = entry['robot']  # online: the left-out drone stopped, the others go on
            return self._still(self._drones[robot], entry['sent_wall'])
        return False

    def _check_commands(self):
        now = self._clock()
        for entry in self._commands:
            if entry['state'] != 'sent':
                continue
            what = entry['command'] if entry['command'] != 'replan_without' else \
                'replan without drone %d' % entry['robot']
            if self._confirmed(entry):
                entry['state'] = 'confirmed'
                entry['confirmed_after_s'] = round(now - entry['sent_wall'], 2)
                self._log('command', 'command confirmed: %s (after %.1f s)' % (what, now - entry['sent_wall']))
            elif now - entry['sent_wall'] > CONFIRM_TIMEOUT:
                entry['state'] = 'unconfirmed'
                self._log('command', 'command not confirmed within %.0f s: %s' % (CONFIRM_TIMEOUT, what))

    def tick(self):
        """Called periodically (no pose may arrive once everything stands still): re-checks confirmations and
        logs a drone becoming lost, crashed or landed (a silent pose topic makes no callback)."""
        with self._lock:
            before = [e['state'] for e in self._commands]
            self._check_commands()
            changed = before != [e['state'] for e in self._commands]
            for d in self._drones:
                status = self._status(d)
                if status != self._shown_status[d.id]:
                    if status in ('lost', 'crashed', 'landed'):
                        self._log('lost' if status != 'landed' else 'drone', 'drone %d: %s' % (d.id, status))
                    self._shown_status[d.id] = status
                    changed = True
            if changed:
                self.version += 1

    # ---- output ------------------------------------------------------------------------------------------
    def _status(self, d):
        now = self._clock()
        if d.link == 'lost':
            return 'lost'
        if d.last_pose_wall is None:
            return 'waiting'
        if now - d.last_pose_wall > LOST_AFTER and not self._ended:
            return 'lost'
        on_ground = d.position[2] < LANDED_HEIGHT
        if on_ground and d.max_height < LANDED_HEIGHT:
            return 'ready'  # on the ground, not flown yet
        if on_ground and (self._aborted == 'land' or d.armed is False):
            return 'landed'
        if on_ground and d.max_height > 2 * LANDED_HEIGHT:
            return 'crashed'
        if d.left_out or d.in_plan is False:
            return 'left out'
        if self._coverage >= 1.0 or d.completed:
            return 'done'
        if self._aborted == 'return':
            return 'returning'
        if self._held:
            return 'holding'
        return 'flying'

    def snapshot(self, with_grid=True):
        """A JSON-ready dict of everything the page shows; the grid only when with_grid."""
        with self._lock:
            drones = []
            for d in self._drones:
                drones.append({'id': d.id, 'status': self._status(d),
                               'position': list(d.position) if d.position else None,
                               'distance_m': round(d.distance, 2), 'trail': d.trail,
                               'battery': d.battery, 'voltage': d.voltage, 'link': d.link, 'armed': d.armed, 'mode': d.mode})
            commands = [{k: v for k, v in e.items() if k not in ('origin', 'sent_wall')} for e in self._commands]
            snap = {'version': self.version, 'grid_version': self.grid_version, 'robots': self.robots,
                    'coverage': self._coverage, 'sim_elapsed_s': round(self._sim_elapsed, 2),
                    'wall_elapsed_s': round(self._clock() - self._start_wall, 2),
                    'drones': drones, 'events': list(self._events[-100:]), 'commands': commands,
                    'plan_id': self._plan_id, 'report': self._report, 'ended': self._ended}
            if with_grid:
                snap['grid'] = self._grid
            return snap

    def _drone(self, drone):
        if not isinstance(drone, int) or not 0 <= drone < self.robots:
            raise ValueError('drone id %r is not in 0..%d' % (drone, self.robots - 1))
        return self._drones[drone]

    def _log(self, kind, text):
        self._event_seq += 1
        self._events.append({'seq': self._event_seq, 'wall_s': round(self._clock() - self._start_wall, 2),
                             'sim_s': round(self._sim_elapsed, 2), 'kind': kind, 'text': text})
        del self._events[:-MAX_EVENTS]
