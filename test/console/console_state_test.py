#!/usr/bin/python3
"""The console's run state (src/console/console_state.py): statuses, distances, and when a command counts as
done (issue 14 item 2: "only when the swarm has acted on it"). A fake clock, no ROS, no sockets."""

import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..', 'src', 'console'))

import console_state  # noqa: E402
from console_state import ConsoleState  # noqa: E402


class FakeClock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


def command_state(state, command_id):
    return [c for c in state.snapshot()['commands'] if c['id'] == command_id][0]['state']


class States(unittest.TestCase):
    def setUp(self):
        self.clock = FakeClock()
        self.state = ConsoleState(2, clock=self.clock)

    def fly(self, seconds, step=0.1, speed=(1.0, 0.0)):
        """Both drones move at `speed` [m/s] for `seconds`, a pose every `step` s."""
        for _ in range(int(round(seconds / step))):
            self.clock.now += step
            for i in range(2):
                d = self.state.snapshot()['drones'][i]
                x, y, z = d['position'] if d['position'] else (0.0, float(i), 1.0)
                self.state.set_pose(i, x + speed[0] * step, y + speed[1] * step, z)

    def test_distance_is_summed_along_the_poses(self):
        self.state.set_pose(0, 0.0, 0.0, 1.0)
        self.state.set_pose(0, 3.0, 4.0, 1.0)
        self.state.set_pose(0, 3.0, 4.0, 2.0)
        self.assertAlmostEqual(self.state.snapshot()['drones'][0]['distance_m'], 6.0)

    def test_hold_is_confirmed_only_once_the_poses_stop(self):
        self.fly(2.0)
        hold = self.state.command_sent('hold', -1, True, 'HOLD sent to every robot')
        self.fly(1.5)  # still moving: the drones finish their current move
        self.assertEqual(command_state(self.state, hold), 'sent')
        self.fly(0.5, speed=(0.0, 0.0))
        self.assertEqual(command_state(self.state, hold), 'sent', 'still for less than the window')
        self.fly(1.2, speed=(0.0, 0.0))
        self.assertEqual(command_state(self.state, hold), 'confirmed')
        self.assertEqual([d['status'] for d in self.state.snapshot()['drones']], ['holding', 'holding'])

    def test_resume_is_confirmed_once_a_drone_moves(self):
        self.fly(1.0, speed=(0.0, 0.0))
        resume = self.state.command_sent('resume', -1, True, 'RESUME sent')
        self.fly(0.1, speed=(0.5, 0.0))
        self.assertEqual(command_state(self.state, resume), 'sent', '5 cm are not yet a move')
        self.fly(0.5, speed=(0.5, 0.0))
        self.assertEqual(command_state(self.state, resume), 'confirmed')

    def test_offline_replan_is_confirmed_by_the_new_plan(self):
        self.fly(0.5)
        self.state.on_ctrl_signal('START', -1, 1)
        replan = self.state.command_sent('replan_without', 1, True, 'robot 1 left out', plan_id=2)
        self.fly(3.0)
        self.assertEqual(command_state(self.state, replan), 'sent')
        self.state.on_ctrl_signal('REPLAN', 0, 2)
        self.assertEqual(command_state(self.state, replan), 'confirmed')
        self.assertEqual(self.state.snapshot()['drones'][1]['status'], 'left out')
        self.assertIn('new plan 2 sent to the drones', [e['text'] for e in self.state.snapshot()['events']])

    def test_refused_commands_are_never_confirmed(self):
        refused = self.state.command_sent('hold', -1, False, 'the run is over')
        self.fly(3.0, speed=(0.0, 0.0))
        self.assertEqual(command_state(self.state, refused), 'refused')

    def test_land_is_confirmed_on_the_ground_and_shown_landed(self):
        self.fly(1.0)
        land = self.state.command_sent('land', -1, True, 'LAND sent')
        for i in range(2):
            self.state.set_pose(i, 0.0, float(i), 0.1)
        self.assertEqual(command_state(self.state, land), 'confirmed')
        self.assertEqual([d['status'] for d in self.state.snapshot()['drones']], ['landed', 'landed'])

    def test_a_drone_that_falls_is_crashed_and_a_silent_one_lost(self):
        self.fly(1.0)
        self.state.set_pose(0, 1.0, 0.0, 0.05)
        self.clock.now += console_state.LOST_AFTER - 1.0
        self.state.set_pose(0, 1.0, 0.0, 0.05)
        statuses = [d['status'] for d in self.state.snapshot()['drones']]
        self.assertEqual(statuses, ['crashed', 'flying'])
        self.clock.now += 2.0
        self.assertEqual([d['status'] for d in self.state.snapshot()['drones']], ['crashed', 'lost'])
        self.state.tick()
        self.state.tick()
        events = [e['text'] for e in self.state.snapshot()['events']]
        self.assertEqual((events.count('drone 0: crashed'), events.count('drone 1: lost')), (1, 1))

    def test_field_bridge_link_and_battery(self):
        self.fly(0.5)
        self.state.set_vehicle_state(1, link='lost', armed=True, mode='GUIDED', battery=0.42)
        d = self.state.snapshot()['drones'][1]
        self.assertEqual((d['status'], d['battery'], d['mode']), ('lost', 0.42, 'GUIDED'))
        self.assertIn('drone 1: link lost', [e['text'] for e in self.state.snapshot()['events']])
        self.state.set_vehicle_state(0, link='up', in_plan=False)
        self.assertEqual(self.state.snapshot()['drones'][0]['status'], 'left out')

    def test_field_vehicle_state_message_fields(self):
        class Msg:  # the fields of msg/FieldVehicleState.msg (the field bridge's quad_<i>/state)
            link, in_plan, armed, mode = 2, False, True, 'AUTO.LAND'
            battery_remaining, battery_voltage = 57.0, 15.2
        self.assertEqual(console_state.vehicle_state_fields(Msg()),
                         {'link': 'lost', 'in_plan': False, 'armed': True, 'mode': 'AUTO.LAND', 'battery': 0.57,
                          'voltage': 15.2})
        Msg.link, Msg.battery_remaining, Msg.battery_voltage, Msg.mode = 1, -1.0, float('nan'), ''
        fields = console_state.vehicle_state_fields(Msg())
        self.assertEqual((fields['link'], fields['battery'], fields['voltage'], fields['mode']),
                         ('up', None, None, None), 'unknown battery figures are not shown')

    def test_coverage_complete_is_logged_once_and_drones_are_done(self):
        self.fly(0.5)
        self.state.set_coverage(0.5)
        self.state.set_coverage(1.0)
        self.state.set_coverage(1.0)
        events = [e['text'] for e in self.state.snapshot()['events']]
        self.assertEqual(events.count('coverage complete'), 1)
        self.assertEqual([d['status'] for d in self.state.snapshot()['drones']], ['done', 'done'])

    def test_bad_drone_ids_and_grids_are_refused(self):
        with self.assertRaises(ValueError):
            self.state.set_pose(2, 0.0, 0.0, 0.0)
        with self.assertRaises(ValueError):
            self.state.set_grid(2, 2, 1.0, 0.0, 0.0, [0, 0, 0])
        with self.assertRaises(ValueError):
            ConsoleState(0)


if __name__ == '__main__':
    unittest.main()
