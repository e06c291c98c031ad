#!/usr/bin/python3
"""Unit tests of the bridge's parameter and fleet-file validation (issue 12): every bad value is refused with a
ConfigError naming the parameter (the node then exits 2 before connecting anything)."""
import os
import shutil
import tempfile
import unittest

from swarm_coverage_field.fleet import ConfigError, read_fleet, read_timing

FRAME = {'start_positions': [[0.5, 5.5], [5.5, 0.5], [2.5, 2.5]]}


class FleetTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix='fleet_test_')

    def tearDown(self):
        shutil.rmtree(self.folder)

    def fleet(self, text):
        path = os.path.join(self.folder, 'fleet.yaml')
        with open(path, 'w') as f:
            f.write(text)
        return path

    def refused(self, params, parameter, words=''):
        with self.assertRaises(ConfigError) as caught:
            read_fleet(params, FRAME)
        self.assertIn(parameter, caught.exception.parameter)
        self.assertTrue(str(caught.exception).startswith('parameter '))
        self.assertIn(words, str(caught.exception))
        return str(caught.exception)

    def test_emulated_fleet(self):
        vehicles = read_fleet({'robots': 2, 'udp_base_port': 14700, 'z': 2.0, 'z_step': 1.0}, FRAME)
        self.assertEqual([v.url for v in vehicles], ['udpin:127.0.0.1:14700', 'udpin:127.0.0.1:14701'])
        self.assertEqual([v.sysid for v in vehicles], [1, 2])
        self.assertEqual([v.flight_height for v in vehicles], [2.0, 3.0])
        self.assertEqual([v.origin for v in vehicles], [(0.5, 5.5, 0.0), (5.5, 0.5, 0.0)])

    def test_fleet_file(self):
        path = self.fleet('''geodetic_origin: [44.4, 8.9, 10.0]
vehicles:
  - {url: "udpin:0.0.0.0:14540", sysid: 1, autopilot: px4, origin: [1.0, 2.0, 0.0], failsafe: rtl}
  - {url: /dev/ttyUSB0, sysid: 2, autopilot: ardupilot, home: [44.4, 8.9, 25.0], flight_height: 4.0}
''')
        vehicles = read_fleet({'robots': 2, 'fleet': path}, FRAME)
        self.assertEqual(vehicles[0].origin, (1.0, 2.0, 0.0))
        self.assertEqual(vehicles[0].failsafe, 'rtl')
        self.assertEqual(vehicles[1].autopilot, 'ardupilot')
        self.assertAlmostEqual(vehicles[1].origin[2], 15.0, places=6)  # 15 m above the map origin
        self.assertAlmostEqual(vehicles[1].origin[0], 0.0, places=6)
        self.assertEqual(vehicles[1].flight_height, 4.0)

    def test_missing_and_bad_files(self):
        self.refused({'robots': 1, 'fleet': os.path.join(self.folder, 'none.yaml')}, '~fleet', 'cannot read')
        self.refused({'robots': 1, 'fleet': self.fleet('vehicles: [')}, '~fleet', 'not valid YAML')
        self.refused({'robots': 1, 'fleet': self.fleet('- 1\n- 2\n')}, '~fleet', 'list "vehicles"')
        self.refused({'robots': 1, 'fleet': self.fleet('vehicles: []\nextra: 1\n')}, '~fleet', "unknown key 'extra'")

    def test_bad_vehicle_entries(self):
        cases = [
            ('{url: "udpin:127.0.0.1:14540", sysid: 300, autopilot: px4}', 'vehicle 0.sysid', '[1, 254]'),
            ('{url: "udpin:127.0.0.1:14540", sysid: 1.5, autopilot: px4}', 'vehicle 0.sysid', 'an integer'),
            ('{url: "udpin:127.0.0.1:14540", sysid: 1, autopilot: inav}', 'vehicle 0.autopilot', 'px4, ardupilot'),
            ('{url: "tcp:127.0.0.1:5760", sysid: 1, autopilot: px4}', 'vehicle 0.url', 'udpin:HOST:PORT'),
            ('{url: "udpin:127.0.0.1:99999", sysid: 1, autopilot: px4}', 'vehicle 0.url', 'port'),
            ('{sysid: 1, autopilot: px4}', 'vehicle 0.url', 'is required'),
            ('{url: "udpin:127.0.0.1:1", sysid: 1, autopilot: px4, colour: red}', 'vehicle 0.colour', 'unknown key'),
            ('{url: "udpin:127.0.0.1:1", sysid: 1, autopilot: px4, failsafe: panic}', 'vehicle 0.failsafe', 'land'),
            ('{url: "udpin:127.0.0.1:1", sysid: 1, autopilot: px4, end_action: hold}', 'vehicle 0.end_action', 'rtl'),
            ('{url: "udpin:127.0.0.1:1", sysid: 1, autopilot: px4, origin: [1, 2]}', 'vehicle 0.origin', 'three'),
            ('{url: "udpin:127.0.0.1:1", sysid: 1, autopilot: px4, home: [44, 8, 0]}', 'vehicle 0.home',
             'geodetic_origin'),
            ('{url: "udpin:127.0.0.1:1", sysid: 1, autopilot: px4, flight_height: -1}', 'vehicle 0.flight_height',
             '[0.3, 120.0]'),
        ]
        for entry, parameter, words in cases:
            self.refused({'robots': 1, 'fleet': self.fleet('vehicles:\n  - %s\n' % entry)}, parameter, words)

    def test_counts_and_duplicates(self):
        one = '  - {url: "udpin:127.0.0.1:1", sysid: 1, autopilot: px4}\n'
        self.refused({'robots': 2, 'fleet': self.fleet('vehicles:\n' + one)}, '~fleet', '1 vehicles for ~robots 2')
        self.refused({'robots': 2, 'fleet': self.fleet('vehicles:\n' + one + one.replace(':1"', ':2"'))},
                     'vehicle 1.sysid', "also vehicle 0's")
        self.refused({'robots': 2, 'fleet': self.fleet('vehicles:\n' + one + one.replace('sysid: 1', 'sysid: 2'))},
                     'vehicle 1.url', "also vehicle 0's")

    def test_bad_node_parameters(self):
        self.refused({}, '~robots')
        self.refused({'robots': 0}, '~robots', '[1, 1000]')
        self.refused({'robots': 'two'}, '~robots', 'an integer')
        self.refused({'robots': 1, 'udp_base_port': 80}, '~udp_base_port', '[1024')
        self.refused({'robots': 1, 'autopilot': 'apm'}, '~autopilot')
        self.refused({'robots': 1, 'z': float('nan')}, '~z')
        self.refused({'robots': 1, 'min_height': 5.0, 'max_height': 2.0}, '~min_height', 'below ~max_height')
        self.refused({'robots': 1, 'fleet': 3}, '~fleet', 'file path')

    def test_timing_parameters(self):
        self.assertEqual(read_timing({}).setpoint_rate, 20.0)
        for name, value, words in [('setpoint_rate', 5.0, '[10.0, 100.0]'), ('link_timeout', 0.0, '[0.5'),
                                   ('offboard_warmup', 0.5, '[1.0'), ('command_attempts', 2.5, 'an integer'),
                                   ('connect_timeout', True, 'a number')]:
            with self.assertRaises(ConfigError) as caught:
                read_timing({name: value})
            self.assertEqual(caught.exception.parameter, '~' + name)
            self.assertIn(words, str(caught.exception))


if __name__ == '__main__':
    unittest.main()
