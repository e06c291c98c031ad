#!/usr/bin/python3
"""rostest fixture, a robot failure in the middle of a run: watches updateLRTACount and kills the node ~node
(e.g. /quad_1_coverage) as soon as robot ~robot has published its update number ~seq."""
import rosnode
import rospy

from swarm_coverage.msg import CountUpdateStamped


class RobotKiller:
    def __init__(self):
        self.node = rospy.get_param('~node')
        self.robot = int(rospy.get_param('~robot'))
        self.seq = int(rospy.get_param('~seq'))
        self.done = False
        self.sub = rospy.Subscriber('updateLRTACount', CountUpdateStamped, self.on_update, queue_size=1000)

    def on_update(self, message):
        if self.done or message.robot != self.robot or message.seq < self.seq:
            return
        self.done = True
        rospy.logwarn('robot_killer: killing %s after its update %d', self.node, message.seq)
        _, failed = rosnode.kill_nodes([self.node])
        if failed:
            rospy.logerr('robot_killer: could not kill %s', self.node)


if __name__ == '__main__':
    rospy.init_node('robot_killer')
    RobotKiller()
    rospy.spin()
