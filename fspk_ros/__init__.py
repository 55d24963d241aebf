"""The aircraft as the ROS ecosystem sees it: frames and TF, nav_msgs/Odometry,
sensor_msgs/NavSatFix and JointState, a URDF (docs/visualise.md). Not a section of the
report: a view of its state, for rviz2, Foxglove and the user's own tools."""
