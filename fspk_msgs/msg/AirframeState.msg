# 機体運動計算部 output: aircraft state at t_k (tasks MOTION, EULER, DCOSINE, EARTH).
# Body axes x forward, y right, z down; earth axes: runway frame (Fig. 2.3), x along the
# centre line from the threshold, z down. SI units.
std_msgs/Header header    # frame_id = "body"
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
float64 u                 # U   body x velocity [m/s]
float64 v                 # V   body y velocity [m/s]
float64 w                 # W   body z velocity [m/s]
float64 p                 # P   roll rate [rad/s]
float64 q                 # Q   pitch rate [rad/s]
float64 r                 # R   yaw rate [rad/s]
float64 phi               # PHI bank angle [rad]
float64 theta             # THETA pitch angle [rad]
float64 psi               # PSI heading [rad], unlimited (Fig. 4.3)
float64 phi_dot           # PHID [rad/s]
float64 theta_dot         # THED [rad/s]
float64 psi_dot           # PSID [rad/s]
float64 l1                # L1 direction cosines, body -> earth (4.3.1-4.3.9)
float64 l2                # L2
float64 l3                # L3
float64 m1                # M1
float64 m2                # M2
float64 m3                # M3
float64 n1                # N1
float64 n2                # N2
float64 n3                # N3
float64 x_e               # XE earth x [m]
float64 y_e               # YE earth y [m]
float64 z_e               # ZE earth z (down) [m]
float64 x_e_dot           # XED [m/s]
float64 y_e_dot           # YED [m/s]
float64 z_e_dot           # ZED [m/s]
float64 h                 # h_A = -ZE, CG altitude [m]
float64 hg                # HG altitude below 30 m [m] (saturates at 30)
