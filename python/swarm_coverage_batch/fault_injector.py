#!/usr/bin/python3
"""A robot failure for a batch run (thesis §1.2, "robots can fail"): waits until the run's sim clock reaches
--at seconds, then kills the ROS node --node (e.g. /quad_1_coverage) as a crash would, and exits.
Started by the batch runner beside the run's roslaunch, with the run's ROS_MASTER_URI.
usage: fault_injector.py --node NODE --at SECONDS"""
import argparse
import sys

import rosnode
import rospy


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--node", required=True, help="the node to kill, e.g. /quad_1_coverage")
    parser.add_argument("--at", type=float, required=True, help="sim time of the failure [s]")
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("batch_fault_injector", anonymous=True, disable_signals=False)
    # the run's clock starts when the simulator starts; wait for it, then for the failure time
    while not rospy.is_shutdown() and rospy.get_time() < args.at:
        rospy.sleep(0.05)
    if rospy.is_shutdown():
        return 0
    rospy.logwarn("batch_fault_injector: killing %s at sim time %.2f s", args.node, rospy.get_time())
    _, failed = rosnode.kill_nodes([args.node])
    if failed:
        rospy.logerr("batch_fault_injector: could not kill %s", args.node)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
