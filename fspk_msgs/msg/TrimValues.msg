# 機体運動計算部 output: the initial values and trim of TASK TRIM:SET (§4.9).
std_msgs/Header header
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
bool converged            # trim residuals below tolerance (a ground start: on its gear)
string status             # "converged", "trimming", or why the trim cannot converge
bool on_ground            # ground start (TAS < 30 kt)
float64 u0                # UO [m/s]
float64 w0                # WO [m/s]
float64 theta0            # THEO [rad]
float64 x0                # XO [m]
float64 y0                # YO [m]
float64 z0                # ZO [m]
float64 throttle_pct      # DT:TRM delta_th0 [%]
float64 elevator          # DE:TRM delta_e0 [rad]
float64 stabilizer        # DH:TRM delta_H0 [rad]
float64 flap              # DF:TRM [rad]
float64 spoiler           # DS:TRM [rad]
float64 residual_u_dot    # [m/s^2]
float64 residual_w_dot    # [m/s^2]
float64 residual_q_dot    # [rad/s^2]
float64 residual_gamma    # flight-path angle error [rad]
