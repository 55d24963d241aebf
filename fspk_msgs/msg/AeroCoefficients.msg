# 空力モデル部 output at t_k (tasks AERO:LNG, AERO:LTD, WINGBODY ... GROUND).
# Totals are about the CG in wind axes; components about the reference point (Table 6.1).
std_msgs/Header header    # frame_id = "wind"
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
float64 c_l               # CL (6.1.1)
float64 c_d               # CD (6.1.2)
float64 c_m               # CM (6.1.3)
float64 c_y               # CY (6.2.1)
float64 c_roll            # CR C_l (6.2.2)
float64 c_n               # CN (6.2.3)
float64 epsilon           # EPS downwash (6.1.5) [rad]
float64 alpha_max_deg     # ALPMX (6.3.17) [deg]
float64 sidewash_deg      # SGMA (6.3.14) [deg]
float64 q_h_ratio         # QH q_H / q_inf (6.5.14)
float64 alpha_h_deg       # ALPT tail angle of attack (6.5.1) [deg]
float64 q_v_ratio         # QV q_V / q_inf (6.6.13)
float64 alpha_v_deg       # BETV fin angle of attack (6.6.1) [deg]
# component breakdown, order [C_L, C_D, C_m, C_Y, C_l, C_n]
float64[6] wing_body      # WINGBODY  CLWB CDWB CMWB CYWB CRWB CNWB
float64[6] dynamic        # AERO:DYN  CLDYN - CMDYN CYDYN CRDYN CNDYN
float64[6] htail          # HTAIL     CLH CDH CMH - - -
float64[6] vtail          # VTAIL     - CDV - CYV CRV CNV
float64[6] spoiler        # SPOILER   CLSP CDSP CMSP CYSP CRSP CNSP
float64[6] aileron        # AILERON   - CDAIL - CYAIL CRAIL CNAIL
float64[6] ground         # GROUND    CLGE CDGE CMGE - - -
float64[6] user           # [dC_L] .. [dC_n] from a user's aero node
float64[6] cg_correction  # - - dC_m_cg - dC_l_cg dC_n_cg (6.1.4, 6.2.4, 6.2.5)
float64 epsilon_wb_deg    # EPWB [deg]
float64 epsilon_ge_deg    # EPGE [deg]
