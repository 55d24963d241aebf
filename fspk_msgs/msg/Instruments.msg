# 計器信号発生部 output at t_k (UNIT:CNV, ADI:HSI, FLOW:IND, TRIM:IND).
std_msgs/Header header
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
# UNIT:CNV (§9.1)
float64 tas_kt            # TAS:KT
float64 eas_kt            # EAS:KT
float64 alt_ft            # ALT:FT
float64 gamma_deg         # GAM:DG
float64 alpha_deg         # ALP:DG
float64 beta_deg          # BET:DG
float64 p_deg_s           # P:DG
float64 q_deg_s           # Q:DG
float64 r_deg_s           # R:DG
float64 phi_deg           # PHI:DG
float64 theta_deg         # THE:DG
float64 psi_deg           # PSI:DG
# ADI:HSI (9.2.1-9.2.9)
float64 gamma             # GAM flight-path angle (9.2.1) [rad]
float64 distance_nm       # DIST D_A/C (9.2.2) [n.m.]
float64 glide_slope_deg   # GSLOPE gamma_GS (9.2.3) [deg]
float64 gs_error_deg      # delta gamma_GS (9.2.4) [deg], + above the beam
float64 loc_error_deg     # delta gamma_LOC (9.2.5) [deg], + right of the centre line
float64 gs_dots           # DOT:GS (9.2.6), held at full scale +-2.5 outside it
float64 loc_dots          # DOT:LC (9.2.7), held at full scale +-2.5 outside it
bool gs_valid             # the glide-slope receiver is in its coverage (flag out of view)
bool loc_valid            # the localizer receiver is in its coverage
float64 ball_angle        # theta_B (9.2.8) [rad], filtered
float64 n_z               # N_z (9.2.9) [g], filtered
float64 turn_needle       # NEEDLE turn rate [rad/s], filtered
float64 sin_psi           # SINPSI
float64 cos_psi           # COSPSI
float64 adi_pitch_deg     # indicated pitch (gyro horizon when on) [deg]
float64 adi_bank_deg      # indicated bank [deg]
# FLOW:IND (§9.3)
float64 ias_kt            # indicated airspeed [kt], filtered
int32 ias_digital_kt      # VEL:DO
float64 roc_ft_min        # rate of climb with static-pressure lag [ft/min]
float64 alt_ind_ft        # indicated altitude [ft]
float64 alpha_ind_deg     # [deg]
float64 alpha_max_ind_deg # stall warning reference [deg]
bool stall_warning        # alpha >= alpha_max - margin
float64 beta_ind_deg      # [deg]
float64 gamma_ind_deg     # [deg]
# TRIM:IND (§9.4)
float64 power_left        # PWR:LH mean thrust level, left engines (0..1); INIT with MASTER 1: DT:CP
float64 power_right       # PWR:RH
float64 elevator_deg      # ELV
float64 stabilizer_deg    # TAIL
float64 flap_deg          # USB
float64 spoiler_deg       # SPBLV
bool[3] gear_lamp         # GLMP:N/L/R
float64 led_ao            # LED:AO trim panel readout: UO [kt] in INIT, sqrt(U:RMS) [m/s] in RUN
bool ground               # GRND: a wheel on the ground
# normalised analog outputs (-1..1; scalings in config/instruments.yaml)
string[] analog_names
float64[] analog
