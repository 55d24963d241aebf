# TASK SWITCH: the word flags (Table A-1) at t_k; names[i] has value values[i].
std_msgs/Header header
uint64 frame
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
string[] names
int32[] values
uint32[] bits             # LAMP:0, LAMP:2, LAMP:9: the flags as panel bit words (config/flags.yaml)
uint32 lamp_a             # LAMP:A: trim-set lamps T, H, E (bits 0-2), SCASOFF (bit 3)
uint32 lamp_b             # LAMP:B: no lamp of fspk's (0)
