#!/usr/bin/python3
"""config/swarm_coverage.rviz (issue 14 item 4) shows the topics the nodes really publish, with the display type
that fits each message: the count map (rviz/Map of nav_msgs/OccupancyGrid `count_map`), the trails (rviz/Path of
`quad_<i>/trail`) and the drones (rviz/MarkerArray of `drone_markers`). The names are read from the sources that
publish them (include/swarm_coverage/ros/topic_names.h, scripts/ground_station), so a rename breaks this test."""

import os
import re
import unittest

import yaml

ROOT = os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..')


def read(path):
    with open(os.path.join(ROOT, path)) as f:
        return f.read()


class RvizConfig(unittest.TestCase):
    def setUp(self):
        config = yaml.safe_load(read('config/swarm_coverage.rviz'))
        self.manager = config['Visualization Manager']
        self.displays = {}
        for d in self.manager['Displays']:
            topic = d.get('Topic', d.get('Marker Topic'))
            if topic:
                self.displays[topic] = d['Class']

    def test_fixed_frame_is_the_nodes_frame(self):
        self.assertEqual(self.manager['Global Options']['Fixed Frame'], 'map')
        self.assertIn('frame_id = "map"', read('include/swarm_coverage/ros/coverage_monitor_node.h'))

    def test_count_map_trails_and_markers(self):
        names = read('include/swarm_coverage/ros/topic_names.h')
        count_map = re.search(r'kCountMapTopic = "([^"]+)"', names).group(1)
        self.assertEqual(self.displays.get('/' + count_map), 'rviz/Map')
        self.assertIn('"quad_" + std::to_string(robot) + "/trail"', names)
        for i in range(6):
            self.assertEqual(self.displays.get('/quad_%d/trail' % i), 'rviz/Path', i)
        self.assertIn("rospy.Publisher('drone_markers', MarkerArray", read('scripts/ground_station'))
        self.assertEqual(self.displays.get('/drone_markers'), 'rviz/MarkerArray')


if __name__ == '__main__':
    unittest.main()
