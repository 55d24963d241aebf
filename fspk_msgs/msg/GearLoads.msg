# 脚運動計算部 output at t_k (tasks MOTION:G, OLEOTIRE, GEAR). Body axes, SI.
# Per-leg arrays are [nose, left main, right main].
std_msgs/Header header    # frame_id = "body"
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
float64 x_g               # XG (5.3.31) [N]
float64 y_g               # YG [N]
float64 z_g               # ZG [N]
float64 l_g               # LG (5.3.34) [N m]
float64 m_g               # MG [N m]
float64 n_g               # NG [N m]
float64 hga               # HGA altitude used by the gear [m]
float64[3] wheel_height   # H_GN, H_GL, H_GR (5.1.1-5.1.3) [m]
float64[3] deflection     # DX:N/L/R total leg deflection (5.1.4-5.1.6) [m]
float64[3] cornering      # CA:N/L/R cornering angle (5.1.15-5.1.17) [rad]
float64[3] oleo           # OLEO:N/L/R oleo stroke x [m]
float64[3] oleo_rate      # oleo stroke rate (5.2.16-5.2.21) [m/s]
float64[3] tire           # TIRE:N/L/R tire deflection y (5.2.1-5.2.3) [m]
float64[3] tire_force     # FV:NOSE/LEFT/RIGHT (5.2.4-5.2.6) [N]
float64[3] oleo_force     # FS:NOSE/LEFT/RIGHT (5.2.7-5.2.9) [N]
float64[3] rx             # RX earth-axis reaction (5.3.1) [N]
float64[3] ry             # RY [N]
float64[3] rz             # RZ [N]
bool[3] on_ground         # leg in contact
