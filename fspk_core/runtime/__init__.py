"""The lockstep runtime: section nodes, the clock, the launcher, topics, the CDR codec, the
in-process core loop. With recording/, the only layer of fspk_core that imports rclpy."""
