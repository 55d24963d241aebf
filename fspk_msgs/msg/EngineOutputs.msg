# エンジン・モデル部 output at t_k (tasks ENGINE, EFORCE). Arrays are per engine 1..4
# (entries past n_e are zero); engines 1,2 on the left wing, 3,4 on the right.
std_msgs/Header header    # frame_id = "body"
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
uint8 n_engines           # NENG n_e
float64 k_ef              # AEO K_EF engine-failure transition coefficient (7.1.6)
uint8 failed_engine       # m, 0 = none
float64 c_j               # CJ total gross-thrust coefficient
float64[4] c_j_engine     # CJ:1..CJ:4
float64 c_j_aeo           # CJAEO normal-side one-engine-out coefficient
float64 c_j_left          # CJL
float64 c_j_right         # CJR
float64 thrust            # THRUST F_G total gross thrust (7.1.5) [N]
float64[4] thrust_engine  # F_Gi (7.1.4) [N]
float64[4] thrust_level   # TH:1..TH:4 delta_T_i (7.1.1), 0..1
float64 f_g_max           # F_Gmax (7.1.3) [N]
bool[4] running           # EGSG per engine
float64 x_t               # XT very-low-speed thrust x (7.2.1) [N]
float64 z_t               # ZT (7.2.2) [N]
