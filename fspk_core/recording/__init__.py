"""rosbag2 (MCAP) files: the bag reader/writer, the recorder node, recovery of a killed run."""
