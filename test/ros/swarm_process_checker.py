#!/usr/bin/python3
"""rostest checker of the nodelet layout's size (issue 11): waits until every one of ~robots robots is up (a
publisher on each quad_<i>/target and quad_<i>/pose, and updateLRTACount subscribed), then checks that the run is a
few processes, not one or two per robot: at most ~max_processes processes under the rostest process that started
the run (the master, rosout, the manager; this checker not counted), and at most ~max_node_processes distinct
process ids among the nodes registered at the master. It also checks that the robots' count updates take roscpp's
intra-process path inside the manager (a connection of transport INTRAPROCESS on updateLRTACount in the manager's
bus info). Private params: ~robots, ~manager (default /swarm_manager), ~max_processes (6),
~max_node_processes (3), ~wait (wall seconds for the robots to come up, default 60)."""
import os
import sys
import time
import unittest
import xmlrpc.client

import psutil
import rosgraph
import rospy

PKG = 'swarm_coverage'
CALLER = '/swarm_process_checker'


def system_state(master):
    """(publishers, subscribers): topic -> list of node names, from the master."""
    publishers, subscribers, _ = master.getSystemState()
    return dict(publishers), dict(subscribers)


class SwarmProcessTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('swarm_process_checker', anonymous=True)
        cls.robots = int(rospy.get_param('~robots'))
        cls.manager = rospy.get_param('~manager', '/swarm_manager')
        cls.max_processes = int(rospy.get_param('~max_processes', 6))
        cls.max_node_processes = int(rospy.get_param('~max_node_processes', 3))
        cls.master = rosgraph.Master(CALLER)
        cls.up_after = None
        start = time.time()
        deadline = start + float(rospy.get_param('~wait', 60.0))
        while time.time() < deadline:
            publishers, subscribers = system_state(cls.master)
            if (all(publishers.get('/quad_%d/target' % i) and publishers.get('/quad_%d/pose' % i)
                    for i in range(cls.robots)) and subscribers.get('/updateLRTACount')):
                cls.up_after = time.time() - start
                break
            time.sleep(0.2)

    def setUp(self):
        self.assertIsNotNone(self.up_after, 'not every one of the %d robots came up' % self.robots)

    def test_few_processes(self):
        me = psutil.Process(os.getpid())
        run = [p for p in me.parent().children(recursive=True) if p.pid != me.pid]
        names = sorted(' '.join(p.cmdline()[:1]) for p in run)
        self.assertLessEqual(len(run), self.max_processes, '%d robots: %d processes %s' %
                             (self.robots, len(run), names))

    def test_few_node_processes(self):
        _, _, services = self.master.getSystemState()
        nodes = {n for _, providers in services for n in providers if n != rospy.get_name()}
        pids = set()
        for node in nodes:
            uri = self.master.lookupNode(node)
            _, _, pid = xmlrpc.client.ServerProxy(uri).getPid(CALLER)
            pids.add(pid)
        self.assertLessEqual(len(pids), self.max_node_processes, 'nodes %s in %d processes' % (sorted(nodes), len(pids)))
        self.assertIn(self.manager, nodes)

    def test_updates_are_intra_process(self):
        uri = self.master.lookupNode(self.manager)
        _, _, connections = xmlrpc.client.ServerProxy(uri).getBusInfo(CALLER)
        transports = {c[3] for c in connections if c[4] == '/updateLRTACount'}
        self.assertIn('INTRAPROCESS', transports, 'connections on /updateLRTACount: %s' % connections)


if __name__ == '__main__':
    import rostest
    rostest.rosrun(PKG, 'swarm_process_checker', SwarmProcessTest, sys.argv)
