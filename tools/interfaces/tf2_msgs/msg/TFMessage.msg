# tf2_msgs/TFMessage of ROS 2 Jazzy (ros2/geometry2), the one message of /tf and /tf_static.
# Not among the PyPI wheels of ROS 2 Jazzy: built into the venv like fspk_msgs
# (tools/build_msgs.sh), skipped where a system ROS install provides tf2_msgs.
geometry_msgs/TransformStamped[] transforms
