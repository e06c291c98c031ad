"""The field layer of swarm_coverage (issue 12, docs/field.md): the vehicle link (VehicleLink, with MAVLink 2 as
its first implementation), the per-vehicle flight sequence of the field bridge, coordinate frames, fleet-file
validation, link-fault injection and the PX4-like vehicle emulator. Nothing here imports rospy: the ROS node is
nodes/field_bridge."""
