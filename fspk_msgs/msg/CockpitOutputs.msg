# コクピット信号処理部 output at t_k (COCKPIT, STABIL, SERVO, PULSE, CONNECTOR).
# Surface angles in rad (SI); lever positions in the report's unit, as the suffix says.
std_msgs/Header header
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
float64 flap              # USB delta_f after the servo [rad]
float64 elevator          # ELV delta_e [rad]
float64 aileron           # AIL delta_a [rad]
float64 rudder            # RUD delta_r [rad]
float64 spoiler_left      # SPL [rad]
float64 spoiler_right     # SPR [rad]
float64 stabilizer        # TAIL delta_H [rad]
float64 throttle_pct      # THRLV throttle lever [%]
float64[4] throttle_engine_pct  # delta_th_i per engine [%]
float64 fpc_deg           # FPCLV FPC lever [deg]
float64 speedbrake_deg    # SPBLV speed-brake lever [deg]
float64 steering          # STEER nose-wheel steering gamma_S [rad]
float64 brake_left        # BRK:L C_BL brake friction coefficient
float64 brake_right       # BRK:R C_BR
float64 column_deg        # DC column [deg]
float64 wheel_deg         # DW wheel [deg]
float64 pedal_cm          # DP pedal [cm]
float64 elevator_gear     # DE:GR [deg/deg]
float64 aileron_gear      # DA:GR [deg/deg]
float64 rudder_gear       # DR:GR [deg/cm]
float64 column_cp_deg     # DC:CP processed pilot column [deg]
float64 wheel_cp_deg      # DW:CP [deg]
float64 pedal_cp_cm       # DP:CP [cm]
float64 throttle_cp_pct   # DT:CP [%]
float64 flap_cp_deg       # DF:CP flap lever -> flap angle [deg]
float64 speedbrake_cp_deg # DS:CP [deg]
float64 stabilizer_cp_deg # DH:CP [deg]
float64 elevator_cp_deg   # DE:CP the column's elevator through DE:GR [deg]
float64 feel_trim_deg     # the feel-trim motor's column neutral (STABIL, Fig. 8.3) [deg]
float64 autopilot_flap    # DFSCAS + DFDCS as CONNECTOR summed them in (engaged, clamped) [rad]
float64 autopilot_spoiler # DSSCAS + DSDCS likewise [rad]
bool lamp_throttle        # LAMP:T trim-set lamp
bool lamp_elevator        # LAMP:E
bool lamp_stabilizer      # LAMP:H
bool scas_engaged
bool dcs_engaged
uint32 rejected_inputs    # inputs rejected so far (non-finite, out of range, wrong frame)
