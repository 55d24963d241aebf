# The 12 pilot signals of Table 8.1 as normalised analog inputs (the AI voltages / 10 V):
# -1..1 for two-sided controls, 0..1 for one-sided. Stamped with the frame they are for.
std_msgs/Header header
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
float64 column            # DC:AI
float64 wheel             # DW:AI
float64 pedal             # DP:AI
float64 throttle          # DT:AI
float64 fpc               # FP:AI
float64 flap_lever        # DF:AI
float64 speedbrake        # DS:AI
float64 aileron_trim      # AT:AI
float64 rudder_trim       # RT:AI
float64 steering          # ST:AI
bool brake_right          # SWITCH:0 #12
bool brake_left           # SWITCH:0 #13
bool panel                # switch_words come from a panel: SWITCH unpacks them into flags
uint32[3] switch_words    # SWITCH:0..2 bit words (config/flags.yaml's map)
