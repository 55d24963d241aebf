# A user's aerodynamic contribution [dC_L] .. [dC_n] (6.1.1-6.2.3), stamped k.
std_msgs/Header header
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
float64 d_c_l
float64 d_c_d
float64 d_c_m
float64 d_c_y
float64 d_c_roll
float64 d_c_n
