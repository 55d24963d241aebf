# The aircraft as ROS tools see it (fspk_ros, docs/visualise.md). A scenario's `site:`
# overrides the site.
site:                        # the runway threshold: the origin of runway_ned and of map
  latitude_deg: 35.3944      # Gifu air base, where NAL's USB STOL research aircraft Asuka
  longitude_deg: 136.8694    # made its flight tests (representative: docs/report-gaps.md)
  elevation_m: 39.0
  heading_deg: 100.0         # true heading of the runway centre line (runway_ned's x axis)
earth_radius_m: 6371000.0    # flat earth about the site (NavSatFix): a sphere's radius
# /tf, odom, fix and joint_states are published (and recorded) at this rate of simulated
# time, on the frames k that are multiples of the frame rate over it (the same frames in
# every layout): enough for a picture, and a frame of the graph costs less (docs/performance.md)
publish_rate_hz: 25.0
# URDF geometry (fspk_ros/urdf.py): the visual shapes; the joints' positions come from the
# aircraft data (gear, eye point, clearance points)
fuselage: {length_m: 29.0, radius_m: 1.9, nose_x_m: 13.0}
wing: {chord_m: 4.1}
