#!/usr/bin/python3
"""rostest fixture, a robot failure in the middle of a run: watches updateLRTACount and, as soon as robot ~robot has
published its update number ~seq, kills it: the node ~node (e.g. /quad_1_coverage, one process per node), or, when
~kill_topic is set (e.g. /online_quads/kill_robot, the nodelet layout), publishes ~robot there (the swarm host's
fault injection, launch/README.md)."""
import rosnode
import rospy
from std_msgs.msg import Int32

from swarm_coverage.msg import CountUpdateStamped


class RobotKiller:
    def __init__(self):
        self.node = rospy.get_param('~node', '')
        self.kill_topic = rospy.get_param('~kill_topic', '')
        self.robot = int(rospy.get_param('~robot'))
        self.seq = int(rospy.get_param('~seq'))
        self.done = False
        self.kill_pub = rospy.Publisher(self.kill_topic, Int32, queue_size=1, latch=True) if self.kill_topic else None
        self.sub = rospy.Subscriber('updateLRTACount', CountUpdateStamped, self.on_update, queue_size=1000)

    def on_update(self, message):
        if self.done or message.robot != self.robot or message.seq < self.seq:
            return
        self.done = True
        if self.kill_pub:
            rospy.logwarn('robot_killer: robot %d dies (%s) after its update %d', self.robot, self.kill_topic,
                          message.seq)
            self.kill_pub.publish(Int32(self.robot))
            return
        rospy.logwarn('robot_killer: killing %s after its update %d', self.node, message.seq)
        _, failed = rosnode.kill_nodes([self.node])
        if failed:
            rospy.logerr('robot_killer: could not kill %s', self.node)


if __name__ == '__main__':
    rospy.init_node('robot_killer')
    RobotKiller()
    rospy.spin()
