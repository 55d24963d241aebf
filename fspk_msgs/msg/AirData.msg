# 機体運動計算部 output: the air around the aircraft at t_k (tasks AIRFLOW, FLOWANGL, WIND).
# Body axes; SI except where the suffix says (report: ALPR/BETR are degrees).
std_msgs/Header header    # frame_id = "body"
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
float64 rho               # RHO density [kg/m^3]
float64 temperature       # static temperature [K]
float64 pressure          # static pressure [Pa]
float64 sound_speed       # C_S [m/s]
float64 u_a               # UA relative wind (4.5.1) [m/s]
float64 v_a               # VA [m/s]
float64 w_a               # WA [m/s]
float64 p_a               # PA (4.5.4) [rad/s]
float64 q_a               # QA [rad/s]
float64 r_a               # RA [rad/s]
float64 tas               # TAS V_TAS (4.5.7) [m/s]
float64 eas               # EAS V_EAS (4.5.8) [m/s]
float64 mach              # MACH (4.5.9)
float64 qbar              # QQ q_inf (4.5.10) [Pa]
float64 qbar_s            # QS q_inf * S [N]
float64 alpha_body        # ALPH alpha_A at the CG (4.6.1) [rad]
float64 beta_body         # BETA beta_A (4.6.2) [rad]
float64 alpha_ref_deg     # ALPR alpha at the reference point (4.6.3) [deg]
float64 beta_ref_deg      # BETR beta at the reference point (4.6.4) [deg]
float64 alpha_dot         # ALPD (4.6.8) [rad/s]
float64 beta_dot          # BETD (4.6.9) [rad/s]
float64 p_hat             # PNOR P_w b / 2V (4.6.10)
float64 q_hat             # QNOR Q_w c / 2V (4.6.11)
float64 r_hat             # RNOR R_w b / 2V (4.6.12)
float64 alpha_hat         # ANOR alpha_dot c / 2V (4.6.13)
float64 beta_hat          # BNOR beta_dot b / 2V (4.6.14)
float64 cos_alpha         # CALP
float64 sin_alpha         # SALP
float64 u_wind            # UWIND U_g, body-axis wind (4.10.13) [m/s]
float64 v_wind            # VWIND V_g [m/s]
float64 w_wind            # WWIND W_g [m/s]
float64 p_wind            # PWIND P_g [rad/s]
float64 q_wind            # QWIND Q_g [rad/s]
float64 r_wind            # RWIND R_g [rad/s]
float64 x_wind            # XWIND earth-axis wind (4.10.19) [m/s]
float64 y_wind            # YWIND [m/s]
float64 z_wind            # ZWIND [m/s]
float64 u_rms             # U:RMS running mean square of u_rg [m^2/s^2]
