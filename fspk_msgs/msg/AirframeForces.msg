# 機体運動計算部 output published during frame k and STAMPED k-1: forces, moments and
# accelerations evaluated at state k-1, the derivatives AB2 used to reach state k
# (tasks AIRFORCE, FORCE, MOTION). Body axes, SI (forces in N, moments in N m).
std_msgs/Header header    # stamp = t_{k-1}, frame_id = "body"
uint64 frame              # k-1
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
float64 x_a               # XA aerodynamic force x [N]
float64 y_a               # YA [N]
float64 z_a               # ZA [N]
float64 l_a               # LA aerodynamic rolling moment [N m]
float64 m_a               # MA [N m]
float64 n_a               # NA [N m]
float64 x                 # X total force (4.8.1) [N]
float64 y                 # Y [N]
float64 z                 # Z [N]
float64 l                 # L total moment [N m]
float64 m                 # M [N m]
float64 n                 # N [N m]
float64 a_x               # AX = X/m (4.1.1) [m/s^2]
float64 a_y               # AY [m/s^2]
float64 a_z               # AZ [m/s^2]
float64 u_dot             # UD (4.1.4) [m/s^2]
float64 v_dot             # VD [m/s^2]
float64 w_dot             # WD [m/s^2]
float64 p_dot             # PD (4.1.7) [rad/s^2]
float64 q_dot             # QD [rad/s^2]
float64 r_dot             # RD [rad/s^2]
