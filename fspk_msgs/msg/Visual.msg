# 模擬視界信号発生部 output at t_k (EYEPOINT 10.2.1-10.2.6, VISUAL).
std_msgs/Header header    # frame_id = "earth"
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
float64 x_eye             # X:EYE eye point, earth axes [m]
float64 y_eye             # Y:EYE [m]
float64 z_eye             # Z:EYE [m]
float64 theta_eye         # P:EYE [rad]
float64 phi_eye           # B:EYE [rad]
float64 psi_eye           # D:EYE [rad]
float64 x_vd              # X:VD filtered, normalised camera drive (-1..1)
float64 y_vd              # Y:VD
float64 z_vd              # Z:VD
float64 theta_vd          # THE:VD
float64 phi_vd            # PHI:VD
float64 psi_vd            # PSI:VD
