#!/usr/bin/python3
"""rostest checker of the ground_station node: it publishes quad_<i>/pose for 2 drones and a coverage figure,
then expects them in the console's /api/state (plain HTTP, loopback, no token needed to read) and as markers on
drone_markers (a sphere and a label per drone, at the poses); a control without the token answers 401."""
import json
import os
import sys
import time
import unittest
import urllib.error
import urllib.request

import rospy
from geometry_msgs.msg import PoseStamped
from std_msgs.msg import Float32
from visualization_msgs.msg import MarkerArray

PKG = 'swarm_coverage'
POSES = [(1.5, 2.5, 1.0), (4.5, 0.5, 1.5)]


def wait_until(what, limit, probe):
    deadline = time.monotonic() + limit
    while time.monotonic() < deadline and not rospy.is_shutdown():
        value = probe()
        if value:
            return value
        time.sleep(0.2)
    raise AssertionError('%s: not within %.0f s wall' % (what, limit))


class GroundStation(unittest.TestCase):
    def test_poses_reach_the_page_state_and_the_markers(self):
        url_file = rospy.get_param('~url_file')
        url = wait_until('the console URL', 60, lambda: os.path.exists(url_file) and open(url_file).read().split()[0])
        markers = []
        rospy.Subscriber('drone_markers', MarkerArray, lambda m: markers.append(m), queue_size=10)
        pubs = [rospy.Publisher('quad_%d/pose' % i, PoseStamped, queue_size=10) for i in range(2)]
        coverage = rospy.Publisher('coverage', Float32, queue_size=1, latch=True)
        coverage.publish(Float32(0.25))

        def publish():
            for pub, (x, y, z) in zip(pubs, POSES):
                msg = PoseStamped()
                msg.header.frame_id = 'map'
                msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = x, y, z
                msg.pose.orientation.w = 1.0
                pub.publish(msg)

        def state():
            publish()
            with urllib.request.urlopen(url + 'api/state', timeout=30) as r:
                s = json.loads(r.read().decode())
            return s if all(d['position'] for d in s['drones']) and s['coverage'] > 0.2 else None

        s = wait_until('both poses and the coverage in /api/state', 60, state)
        for d, pose in zip(s['drones'], POSES):
            self.assertEqual(tuple(d['position']), pose)
        self.assertAlmostEqual(s['coverage'], 0.25)

        def placed():
            publish()
            if not markers:
                return None
            spheres = {m.id: m for m in markers[-1].markers if m.type == m.SPHERE}
            return spheres if len(spheres) == 2 else None

        spheres = wait_until('a sphere marker per drone on drone_markers', 60, placed)
        for i, (x, y, z) in enumerate(POSES):
            p = spheres[2 * i].pose.position
            self.assertEqual((p.x, p.y, p.z), (x, y, z))
            self.assertEqual(spheres[2 * i].header.frame_id, 'map')
        labels = [m.text for m in markers[-1].markers if m.type == m.TEXT_VIEW_FACING]
        self.assertEqual(sorted(labels), ['quad_0', 'quad_1'])

        request = urllib.request.Request(url + 'api/command', data=b'{"command": "hold"}', method='POST',
                                         headers={'Content-Type': 'application/json'})
        with self.assertRaises(urllib.error.HTTPError) as refused:
            urllib.request.urlopen(request, timeout=30)
        self.assertEqual(refused.exception.code, 401)


if __name__ == '__main__':
    import rostest
    rospy.init_node('ground_station_checker')
    rostest.rosrun(PKG, 'ground_station', GroundStation, sys.argv)
