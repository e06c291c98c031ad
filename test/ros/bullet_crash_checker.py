#!/usr/bin/python3
"""rostest checker of a crash in bullet_sim: acting as quad node 0, it answers every quad_0/pose with a target
inside the building east of the vehicle; the vehicle must crash into the building's west wall, stop publishing
its pose, and the FinishSim service must count one collision and list the pictures.
Private params: ~target_x, ~target_y, ~target_z [m] (the target), ~wall_x [m] (the building's west face)."""
import os
import struct
import sys
import threading
import time
import unittest

import genpy
import rospy
import rostest
from swarm_coverage.srv import FinishSim

PKG = 'swarm_coverage'


class PoseStamped(genpy.Message):
    """geometry_msgs/PoseStamped on the wire, written by hand: Debian ships no python3-geometry-msgs by default.
    Only serialize() (for publishing) and parse_position() (of a received AnyMsg buffer) are needed."""
    _type = 'geometry_msgs/PoseStamped'
    _md5sum = 'd3812c3cbc69362b77dc0b19b345f8f5'
    _has_header = False  # rospy must not touch the header
    _full_text = ''
    _slot_types = []
    __slots__ = ['x', 'y', 'z']

    def __init__(self, x=0.0, y=0.0, z=0.0):  # pylint: disable=super-init-not-called
        self.x, self.y, self.z = x, y, z

    def serialize(self, buff):
        frame = b'map'
        buff.write(struct.pack('<III', 0, 0, 0))  # seq, stamp (the sim does not read it)
        buff.write(struct.pack('<I', len(frame)) + frame)
        buff.write(struct.pack('<7d', self.x, self.y, self.z, 0.0, 0.0, 0.0, 1.0))

    @staticmethod
    def parse_position(data):
        """(x, y, z) of a serialized PoseStamped."""
        (frame_length,) = struct.unpack_from('<I', data, 12)
        return struct.unpack_from('<3d', data, 16 + frame_length)


class BulletCrashTest(unittest.TestCase):

    def test_crash_is_counted_and_ends_the_poses(self):
        rospy.init_node('bullet_crash_checker')
        target = PoseStamped(float(rospy.get_param('~target_x')), float(rospy.get_param('~target_y')),
                             float(rospy.get_param('~target_z')))
        wall_x = float(rospy.get_param('~wall_x'))
        lock = threading.Lock()
        seen = {'count': 0, 'last': None, 'at': None}
        publisher = rospy.Publisher('quad_0/target', PoseStamped, queue_size=10)

        def on_pose(pose):
            with lock:
                seen['count'] += 1
                seen['last'] = PoseStamped.parse_position(pose._buff)
                seen['at'] = time.time()
            publisher.publish(target)

        rospy.Subscriber('quad_0/pose', rospy.AnyMsg, on_pose, tcp_nodelay=True)
        deadline = time.time() + 30.0
        stopped = False
        while time.time() < deadline and not stopped:
            time.sleep(0.1)
            with lock:
                stopped = seen['count'] > 10 and time.time() - seen['at'] > 2.0
        self.assertTrue(stopped, 'the vehicle kept publishing its pose (%d poses)' % seen['count'])
        last_x = seen['last'][0]
        self.assertLess(last_x, wall_x, 'the last pose is not west of the building')
        self.assertGreater(last_x, wall_x - 1.0)

        rospy.wait_for_service('finish_sim', timeout=10.0)
        result = rospy.ServiceProxy('finish_sim', FinishSim)()
        self.assertEqual(result.kind, 'bullet')
        self.assertEqual(result.collisions, 1)
        self.assertGreater(result.sim_time_s, 0.0)
        self.assertEqual(result.error, '')
        self.assertEqual(sorted(os.path.basename(p) for p in result.images),
                         ['heat_map.png', 'perspective_view.png', 'top_view.png'])
        for path in result.images:
            self.assertGreater(os.path.getsize(path), 0, path)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'bullet_crash', BulletCrashTest, sys.argv)
