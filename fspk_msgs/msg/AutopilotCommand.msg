# SCAS or DCS commands (Table 8.4), stamped k by the control law; the cockpit uses them at
# k+1 (the computing delay of a digital flight-control computer, DESIGN §2).
std_msgs/Header header
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
float64 wheel_deg         # DWSCAS / DWDCS [deg]
float64 throttle_pct      # DTSCAS / DTDCS [%]
float64 flap              # DFSCAS / DFDCS [rad]
float64 spoiler           # DSSCAS / DSDCS [rad]
float64 stabilizer        # DHSCAS / DHDCS [rad]
float64 elevator          # DESCAS / DEDCS [rad]
float64 aileron           # DASCAS / DADCS [rad]
float64 rudder            # DRSCAS / DRDCS [rad]
