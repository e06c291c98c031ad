"""Validation of the field bridge's parameters and fleet file (issue 12). Every bad value raises ConfigError
naming the parameter (and the fleet file and vehicle), before anything connects; the node exits 2."""
import math
import re

import yaml

from swarm_coverage_field.vehicle_session import SessionTiming, VehicleConfig

AUTOPILOTS = ('px4', 'ardupilot')
ACTIONS = ('land', 'rtl', 'hold')
END_ACTIONS = ('land', 'rtl')
VEHICLE_KEYS = ('url', 'sysid', 'autopilot', 'origin', 'home', 'flight_height', 'failsafe', 'end_action', 'baud')


class ConfigError(ValueError):
    """A bad parameter: str() is the whole message, `parameter` its name."""

    def __init__(self, parameter, message):
        ValueError.__init__(self, 'parameter %s: %s' % (parameter, message))
        self.parameter = parameter


def checked_number(name, value, low=None, high=None, integer=False):
    """`value` when it is a number (an int with `integer`) in [low, high]; else ConfigError naming `name`."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or (integer and not isinstance(value, int)):
        raise ConfigError(name, 'must be %s, not %r' % ('an integer' if integer else 'a number', value))
    if not math.isfinite(value) or (low is not None and value < low) or (high is not None and value > high):
        raise ConfigError(name, 'must be in [%s, %s], not %r' % (low, high, value))
    return value


def _choice(name, value, choices):
    if value not in choices:
        raise ConfigError(name, 'must be one of %s, not %r' % (', '.join(choices), value))
    return value


def _triple(name, value):
    if isinstance(value, str):
        parts = [p for p in re.split(r'[,\s]+', value.strip()) if p]
        try:
            value = [float(p) for p in parts]
        except ValueError:
            raise ConfigError(name, 'must be three numbers, not %r' % value)
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise ConfigError(name, 'must be three numbers, not %r' % (value,))
    return tuple(float(checked_number(name, v)) for v in value)


def check_url(name, url):
    """udpin:HOST:PORT, udpout:HOST:PORT, udp:HOST:PORT or a serial device path (/dev/...[,BAUD])."""
    if not isinstance(url, str) or not url:
        raise ConfigError(name, 'must be a connection URL (udpin:HOST:PORT, udpout:HOST:PORT or /dev/...), not %r'
                          % (url,))
    match = re.match(r'^(udpin|udpout|udp):([^:\s]+):(\d+)$', url)
    if match:
        if not 1 <= int(match.group(3)) <= 65535:
            raise ConfigError(name, 'port must be in [1, 65535]: %r' % url)
        return url
    if re.match(r'^/dev/\S+$', url):
        return url
    raise ConfigError(name, 'must be udpin:HOST:PORT, udpout:HOST:PORT, udp:HOST:PORT or a serial device /dev/..., '
                      'not %r' % url)


def read_timing(params):
    """SessionTiming from the node's private parameters (a dict)."""
    t = SessionTiming()
    t.link_timeout = checked_number('~link_timeout', params.get('link_timeout', t.link_timeout), 0.5, 600.0)
    t.connect_timeout = checked_number('~connect_timeout', params.get('connect_timeout', t.connect_timeout), 1.0, 3600.0)
    t.setpoint_rate = checked_number('~setpoint_rate', params.get('setpoint_rate', t.setpoint_rate), 10.0, 100.0)
    t.offboard_warmup = checked_number('~offboard_warmup', params.get('offboard_warmup', t.offboard_warmup), 1.0, 10.0)
    t.command_retry = checked_number('~command_retry', params.get('command_retry', t.command_retry), 0.1, 30.0)
    t.command_attempts = checked_number('~command_attempts', params.get('command_attempts', t.command_attempts), 1, 100,
                                 integer=True)
    return t


def _vehicle(index, entry, where, defaults, start_position, geodetic_origin):
    prefix = '%s: vehicle %d' % (where, index)
    if not isinstance(entry, dict):
        raise ConfigError(prefix, 'must be a mapping with keys url, sysid, autopilot, ...')
    for key in entry:
        if key not in VEHICLE_KEYS:
            raise ConfigError('%s.%s' % (prefix, key), 'unknown key (allowed: %s)' % ', '.join(VEHICLE_KEYS))
    for key in ('url', 'sysid', 'autopilot'):
        if key not in entry:
            raise ConfigError('%s.%s' % (prefix, key), 'is required')
    url = check_url(prefix + '.url', entry['url'])
    sysid = checked_number(prefix + '.sysid', entry['sysid'], 1, 254, integer=True)
    autopilot = _choice(prefix + '.autopilot', entry['autopilot'], AUTOPILOTS)
    height = float(checked_number(prefix + '.flight_height', entry.get('flight_height', defaults['flight_height']),
                           defaults['min_height'], defaults['max_height']))
    failsafe = _choice(prefix + '.failsafe', entry.get('failsafe', 'land'), ACTIONS)
    end_action = _choice(prefix + '.end_action', entry.get('end_action', 'land'), END_ACTIONS)
    if 'home' in entry and 'origin' in entry:
        raise ConfigError(prefix + '.home', 'give either origin or home, not both')
    if 'home' in entry:
        if geodetic_origin is None:
            raise ConfigError(prefix + '.home', 'needs the fleet\'s geodetic_origin (lat, lon, alt of the map origin)')
        from swarm_coverage_field.coordinates import geodetic_offset
        origin = geodetic_offset(_triple(prefix + '.home', entry['home']), geodetic_origin)
    else:
        origin_value = entry.get('origin', 'start')
        if origin_value == 'start':
            origin = (start_position[0], start_position[1], 0.0)
        else:
            origin = _triple(prefix + '.origin', origin_value)
    config = VehicleConfig(index, url, sysid, autopilot, origin, height, failsafe, end_action)
    config.baud = checked_number(prefix + '.baud', entry.get('baud', 57600), 1200, 4000000, integer=True)
    return config


def read_fleet(params, frame):
    """The vehicles, one VehicleConfig per robot. `params`: the node's private parameters (a dict); `frame`: the
    map frame (field_map_info JSON as a dict). With ~fleet (a YAML file) the vehicles come from it; without, an
    emulated fleet on loopback: vehicle i at udpin:127.0.0.1:(~udp_base_port + i), system id i + 1, ~autopilot."""
    robots = checked_number('~robots', params.get('robots'), 1, 1000, integer=True)
    z = float(checked_number('~z', params.get('z', 1.0), 0.0, 1000.0))
    z_step = float(checked_number('~z_step', params.get('z_step', 0.5), 0.0, 100.0))
    defaults = {'min_height': float(checked_number('~min_height', params.get('min_height', 0.3), 0.0, 1000.0)),
                'max_height': float(checked_number('~max_height', params.get('max_height', 120.0), 0.1, 10000.0))}
    if defaults['min_height'] >= defaults['max_height']:
        raise ConfigError('~min_height', 'must be below ~max_height')
    fleet_file = params.get('fleet', '')
    if not isinstance(fleet_file, str):
        raise ConfigError('~fleet', 'must be a file path, not %r' % (fleet_file,))
    geodetic_origin = None
    if fleet_file:
        try:
            with open(fleet_file) as f:
                document = yaml.safe_load(f)
        except (OSError, IOError) as e:
            raise ConfigError('~fleet', 'cannot read %s: %s' % (fleet_file, e.strerror or e))
        except yaml.YAMLError as e:
            raise ConfigError('~fleet', '%s is not valid YAML: %s' % (fleet_file, str(e).replace('\n', ' ')))
        if not isinstance(document, dict) or not isinstance(document.get('vehicles'), list):
            raise ConfigError('~fleet', '%s must be a mapping with a list "vehicles" (docs/field.md)' % fleet_file)
        for key in document:
            if key not in ('vehicles', 'geodetic_origin'):
                raise ConfigError('~fleet', '%s: unknown key %r (allowed: vehicles, geodetic_origin)' % (fleet_file,
                                                                                                          key))
        if 'geodetic_origin' in document:
            geodetic_origin = _triple('~fleet: %s: geodetic_origin' % fleet_file, document['geodetic_origin'])
        entries = document['vehicles']
        where = '~fleet: %s' % fleet_file
    else:
        base = checked_number('~udp_base_port', params.get('udp_base_port', 14600), 1024, 65535 - robots, integer=True)
        autopilot = _choice('~autopilot', params.get('autopilot', 'px4'), AUTOPILOTS)
        entries = [{'url': 'udpin:127.0.0.1:%d' % (base + i), 'sysid': i + 1, 'autopilot': autopilot}
                   for i in range(robots)]
        where = '~udp_base_port'
    if len(entries) != robots:
        raise ConfigError('~fleet', '%s lists %d vehicles for ~robots %d' % (fleet_file, len(entries), robots))
    vehicles = []
    for i, entry in enumerate(entries):
        defaults['flight_height'] = z + i * z_step
        vehicles.append(_vehicle(i, entry, where, defaults, frame['start_positions'][i], geodetic_origin))
    for key in ('sysid', 'url'):
        seen = {}
        for v in vehicles:
            value = getattr(v, key)
            if value in seen:
                raise ConfigError('%s: vehicle %d.%s' % (where, v.robot, key),
                                  '%r is also vehicle %d\'s' % (value, seen[value]))
            seen[value] = v.robot
    return vehicles
